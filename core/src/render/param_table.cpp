// The parameter table (lfview/render/param_table.hpp): every rendering
// parameter's name, key, algorithms, default, range, help and check, once.
#include "lfview/render/param_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "lfview/render/disparity.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lf {
namespace {

using nlohmann::json;
using A = Algorithm;

[[noreturn]] void fail(const std::string& what, const std::string& text, const std::string& why) {
  throw InputError(what + " " + text + ": " + why);
}

// A whole number in [lo, hi] (no "3.0", no overflow), or nothing.
bool whole(const std::string& s, long long lo, long long hi, int& out) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi) return false;
  out = int(v);
  return true;
}

// A finite number, or nothing.
bool real(const std::string& s, double& out) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) return false;
  out = v;
  return true;
}

// "A,B" split at the comma; false without one.
bool two(const std::string& s, std::string& a, std::string& b) {
  const size_t comma = s.find(',');
  if (comma == std::string::npos) return false;
  a = s.substr(0, comma);
  b = s.substr(comma + 1);
  return true;
}

constexpr int kMaxSize = 1 << 20;  // larger than any MI

const char* kSigmaRule = "sigma must be a finite number > 0, S (both axes) or SX,SY";
double sigma_value(const std::string& what, const std::string& whole_text, const std::string& s) {
  double v = 0;
  if (!real(s, v) || !(v > 0)) fail(what, whole_text, kSigmaRule);
  return v;
}

void read_pov(RenderSettings& s, const std::string& t, const std::string& what) {
  std::string a, b;
  if (!two(t, a, b) || !whole(a, -kMaxSize, kMaxSize, s.view.pov_row) ||
      !whole(b, -kMaxSize, kMaxSize, s.view.pov_col))
    fail(what, t, "expected the point of view R,C: whole offsets from the MI centre (0,0 is the middle)");
}
void read_ps(RenderSettings& s, const std::string& t, const std::string& what) {
  if (!whole(t, 1, kMaxSize, s.patch))
    fail(what, t, "the patch size must be a whole number >= 1, at most the MI size");
}
void read_ws(RenderSettings& s, const std::string& t, const std::string& what) {
  if (t == "auto") {
    s.window = 0;
    return;
  }
  if (!whole(t, 1, kMaxSize, s.window) || s.window % 2 == 0)
    fail(what, t, "the window size must be odd and >= 1 (at least PS, at most the MI size), or auto");
}
void read_sigma(RenderSettings& s, const std::string& t, const std::string& what) {
  std::string a, b;
  if (two(t, a, b)) {
    s.sigma_x = sigma_value(what, t, a);
    s.sigma_y = sigma_value(what, t, b);
  } else {
    s.sigma_x = s.sigma_y = sigma_value(what, t, t);
  }
}
void read_sigma_x(RenderSettings& s, const std::string& t, const std::string& what) {
  s.sigma_x = sigma_value(what, t, t);
}
void read_sigma_y(RenderSettings& s, const std::string& t, const std::string& what) {
  s.sigma_y = sigma_value(what, t, t);
}
void read_block(RenderSettings& s, const std::string& t, const std::string& what) {
  if (!whole(t, 1, kMaxSize, s.block) || s.block % 2 == 0)
    fail(what, t, "the block size must be odd and >= 1, at most the MI size");
}
void read_alpha(RenderSettings& s, const std::string& t, const std::string& what) {
  if (!real(t, s.alpha) || s.alpha < 0) fail(what, t, "alpha must be a finite number >= 0");
}
void read_wsp(RenderSettings& s, const std::string& t, const std::string& what) {
  if (!real(t, s.wsp) || s.wsp < 1 || s.wsp > 64) fail(what, t, "WSP must be a factor 1..64");
}
void read_max_disparity(RenderSettings& s, const std::string& t, const std::string& what) {
  if (t == "all") {
    s.max_disparity = -1;
    return;
  }
  if (!whole(t, 0, kMaxSize, s.max_disparity))
    fail(what, t, "the largest disparity searched must be a whole number >= 0, or all");
}

int patch_of(const RenderSettings& s, const LensletGrid& g) {
  return s.patch > 0 ? s.patch : default_patch(g);
}

const std::vector<ParamDef> kTable = {
    {"pov", "pov", {A::AV, A::SSP, A::SSPB, A::DM, A::DB}, true, true, "R,C", "0,0",
     "Point of view R,C: whole offsets from the MI centre (0,0 is the middle), as far as every "
     "block stays inside the MI.",
     read_pov,
     [](const RenderSettings& s, const LensletGrid&) {
       return json::array({s.view.pov_row, s.view.pov_col});
     }},
    {"ps", "ps", {A::SSP, A::SSPB}, false, true, "N", "the largest odd size <= MI/5",
     "Patch size PS, 1..MI size (SSPB: odd).", read_ps,
     [](const RenderSettings& s, const LensletGrid& g) { return json(patch_of(s, g)); }},
    {"ws", "ws", {A::SSPB}, false, true, "N|auto", "auto (PS x 1.5 rounded down to odd, eq. 31)",
     "Window size WS, odd, PS..MI size, or auto.", read_ws,
     [](const RenderSettings& s, const LensletGrid& g) {
       return json(resolve(g, SspbParams{s.view, patch_of(s, g), s.window, s.sigma_x, s.sigma_y}).window);
     }},
    {"block", "block", {A::DM, A::DB}, true, true, "N",
     "the largest odd size <= 3/8 of the MI (27 for 74-pixel MIs)",
     "Odd block size B of the disparity estimation, 1..MI size.", read_block,
     [](const RenderSettings& s, const LensletGrid& g) {
       return json(s.block > 0 ? s.block : default_block(g));
     }},
    {"alpha", "alpha", {A::DM, A::DB}, true, true, "A", fmt_num(kDefaultAlpha),
     "Regularisation alpha >= 0 of the disparity estimation (eq. 16); 0 is the plain model.",
     read_alpha, [](const RenderSettings& s, const LensletGrid&) { return json(s.alpha); }},
    {"wsp", "wsp", {A::DB}, false, true, "F", fmt_num(kDefaultWsp),
     "Window size percentage, a factor 1..64: each window is its patch size times WSP, rounded "
     "down to odd.",
     read_wsp, [](const RenderSettings& s, const LensletGrid&) { return json(s.wsp); }},
    {"sigma", "sigma", {A::SSPB, A::DB}, false, true, "S|SX,SY", fmt_num(kDefaultSigma),
     "Gaussian sigma of the blending window, > 0: S for both axes or SX,SY.", read_sigma,
     [](const RenderSettings& s, const LensletGrid&) { return json::array({s.sigma_x, s.sigma_y}); }},
    {"max-disparity", "max_disparity", {A::DM, A::DB}, true, false, "N|all",
     "all (every candidate, the spec)",
     "Search disparities 0..N only: faster, but CHANGES the map wherever the scene has larger "
     "disparities.",
     read_max_disparity,
     [](const RenderSettings& s, const LensletGrid&) {
       return s.max_disparity < 0 ? json("all") : json(s.max_disparity);
     }},
};

const std::vector<OldSpelling> kOld = {
    {"sigma-x", "sigma", "deprecated: use sigma SX,SY", read_sigma_x},
    {"sigma-y", "sigma", "deprecated: use sigma SX,SY", read_sigma_y},
    {"sigma_x", "sigma", "deprecated: use \"sigma\": [SX, SY]", read_sigma_x},
    {"sigma_y", "sigma", "deprecated: use \"sigma\": [SX, SY]", read_sigma_y},
};

}  // namespace

const std::vector<ParamDef>& param_table() {
  return kTable;
}
const std::vector<OldSpelling>& old_spellings() {
  return kOld;
}

std::string algorithm_list(const std::vector<Algorithm>& algorithms) {
  std::string s;
  for (size_t i = 0; i < algorithms.size(); ++i)
    s += (i == 0 ? "" : i + 1 == algorithms.size() ? " and " : ", ") + algorithm_name(algorithms[i]);
  return s;
}

bool ParamDef::applies_to(Algorithm a) const {
  for (Algorithm x : algorithms)
    if (x == a) return true;
  return false;
}

std::string ParamDef::not_applicable(Algorithm a, const std::string& what) const {
  return what + " applies to " + algorithm_list(algorithms) + " only, not " + algorithm_name(a);
}

std::string ParamDef::help_line() const {
  std::string h = help;
  if (algorithms.size() < 5) h = algorithm_list(algorithms) + ": " + h;
  return h + " Default " + default_text + ".";
}

const ParamDef* find_param(const std::string& name, const OldSpelling** old) {
  if (old) *old = nullptr;
  for (const ParamDef& d : kTable)
    if (d.name == name || d.json_key == name) return &d;
  for (const OldSpelling& o : kOld)
    if (o.old_name == name) {
      if (old) *old = &o;
      return find_param(o.name);
    }
  return nullptr;
}

void require_applies(const ParamDef& def, Algorithm a, const std::string& what) {
  if (!def.applies_to(a)) throw InputError(def.not_applicable(a, what));
}

std::string json_param_text(const json& v, const std::string& what) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number_integer()) return v.dump();
  if (v.is_number_float()) {
    const double d = v.get<double>();
    // 3.0 stays "3.0" so that a whole-number parameter refuses it.
    return std::isfinite(d) ? v.dump() : "nan";
  }
  if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number())
    return json_param_text(v[0], what) + "," + json_param_text(v[1], what);
  throw InputError(what + ": must be a number, [x, y] or a word such as \"auto\"");
}

}  // namespace lf
