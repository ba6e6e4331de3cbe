// The parameter table (lfview/render/param_table.hpp): every rendering
// parameter's name, key, algorithms, default, range, help and check, once.
#include "lfview/render/param_table.hpp"

#include <cmath>
#include <cstdlib>

#include "lfview/render/disparity.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/numbers.hpp"

namespace lf {
namespace {

using nlohmann::json;
using A = Algorithm;

[[noreturn]] void fail(const std::string& what, const std::string& text, const std::string& why) {
  throw InputError(what + " " + text + ": " + why);
}

// "A,B" split at the comma; false without one.
bool two(const std::string& s, std::string& a, std::string& b) {
  const size_t comma = s.find(',');
  if (comma == std::string::npos) return false;
  a = s.substr(0, comma);
  b = s.substr(comma + 1);
  return true;
}

// Every number goes through lf::parse_number (one message style for every
// command: "--ps 0: must be an integer 1..65535"); sizes are bounded by the
// largest image side lfview accepts.
constexpr long long kMaxSize = 65535;
const NumberRange kPositive{0, HUGE_VAL, false, true};

int size_in(const std::string& what, const std::string& t) {
  return int(parse_integer(what, t, 1, kMaxSize));
}

void read_pov(RenderSettings& s, const std::string& t, const std::string& what) {
  std::string a, b;
  if (!two(t, a, b))
    fail(what, t, "expected the point of view R,C: offsets from the MI centre (0,0 is the middle)");
  s.view.pov_row = int(parse_integer(what, a, -kMaxSize, kMaxSize));
  s.view.pov_col = int(parse_integer(what, b, -kMaxSize, kMaxSize));
}
void read_ps(RenderSettings& s, const std::string& t, const std::string& what) {
  s.patch = size_in(what, t);
}
void read_ws(RenderSettings& s, const std::string& t, const std::string& what) {
  // Odd and PS..MI size: checked against the grid, where the message can give the range.
  s.window = t == "auto" ? 0 : size_in(what, t);
}
void read_sigma(RenderSettings& s, const std::string& t, const std::string& what) {
  std::string a, b;
  if (two(t, a, b)) {
    s.sigma_x = parse_number(what, a, kPositive);
    s.sigma_y = parse_number(what, b, kPositive);
  } else {
    s.sigma_x = s.sigma_y = parse_number(what, t, kPositive);
  }
}
void read_sigma_x(RenderSettings& s, const std::string& t, const std::string& what) {
  s.sigma_x = parse_number(what, t, kPositive);
}
void read_sigma_y(RenderSettings& s, const std::string& t, const std::string& what) {
  s.sigma_y = parse_number(what, t, kPositive);
}
void read_method(RenderSettings& s, const std::string& t, const std::string& what) {
  if (t != "thesis" && t != "robust")
    fail(what, t, "the estimator must be thesis (the default) or robust");
  s.method = parse_disparity_method(t);
}
void read_block(RenderSettings& s, const std::string& t, const std::string& what) {
  s.block = size_in(what, t);
  if (s.block % 2 == 0) fail(what, t, "the block size must be odd and >= 1, at most the MI size");
}
void read_alpha(RenderSettings& s, const std::string& t, const std::string& what) {
  s.alpha = parse_number(what, t, {0, HUGE_VAL});
}
void read_wsp(RenderSettings& s, const std::string& t, const std::string& what) {
  s.wsp = parse_number(what, t, {1, 64});
}
void read_max_disparity(RenderSettings& s, const std::string& t, const std::string& what) {
  s.max_disparity = t == "all" ? -1 : int(parse_integer(what, t, 0, kMaxSize));
}

void read_subpixel(RenderSettings& s, const std::string& t, const std::string& what) {
  if (t != "on" && t != "off") fail(what, t, "must be on or off");
  s.subpixel = t == "on";
}
void read_region(RenderSettings& s, const std::string& t, const std::string& what) {
  if (t == "all") {
    s.region = {};
    return;
  }
  std::string parts[4], rest = t;
  for (int k = 0; k < 3; ++k) {
    std::string a;
    if (!two(rest, a, rest))
      fail(what, t,
           "expected R,C,H,W (micro images: top-left row and column, rows, columns) or all");
    parts[k] = a;
  }
  parts[3] = rest;
  s.region.row = int(parse_integer(what, parts[0], 0, kMaxSize));
  s.region.col = int(parse_integer(what, parts[1], 0, kMaxSize));
  s.region.rows = int(parse_integer(what, parts[2], 1, kMaxSize));
  s.region.cols = int(parse_integer(what, parts[3], 1, kMaxSize));
}

int patch_of(const RenderSettings& s, const LensletGrid& g) {
  return s.patch > 0 ? s.patch : default_patch(g);
}

const std::vector<ParamDef> kTable = {
    {"pov",
     "pov",
     {A::AV, A::SSP, A::SSPB, A::DM, A::DB},
     true,
     true,
     "R,C",
     "0,0",
     "Point of view R,C: whole offsets from the MI centre (0,0 is the middle), as far as every "
     "block stays inside the MI.",
     read_pov,
     [](const RenderSettings& s, const LensletGrid&) {
       return json::array({s.view.pov_row, s.view.pov_col});
     }},
    {"ps",
     "ps",
     {A::SSP, A::SSPB},
     false,
     true,
     "N",
     "the largest odd size <= MI/5",
     "Patch size PS, 1..MI size (SSPB: odd).",
     read_ps,
     [](const RenderSettings& s, const LensletGrid& g) { return json(patch_of(s, g)); }},
    {"ws",
     "ws",
     {A::SSPB},
     false,
     true,
     "N|auto",
     "auto (PS x 1.5 rounded down to odd, eq. 31)",
     "Window size WS, odd, PS..MI size, or auto.",
     read_ws,
     [](const RenderSettings& s, const LensletGrid& g) {
       return json(
           resolve(g, SspbParams{s.view, patch_of(s, g), s.window, s.sigma_x, s.sigma_y}).window);
     }},
    {"method",
     "method",
     {A::DM, A::DB},
     true,
     true,
     "NAME",
     "thesis",
     "Disparity estimator: thesis (spec section 5) or robust (docs/robust-estimator.md: ZNCC "
     "against all neighbours, semi-global matching, textureless MIs filled from their "
     "neighbours; ignores alpha).",
     read_method,
     [](const RenderSettings& s, const LensletGrid&) {
       return json(disparity_method_name(s.method));
     }},
    {"block",
     "block",
     {A::DM, A::DB},
     true,
     true,
     "N",
     "the largest odd size <= 3/8 of the MI (27 for 74-pixel MIs; robust: <= 1/6, 11)",
     "Odd block size B of the disparity estimation, 1..MI size.",
     read_block,
     [](const RenderSettings& s, const LensletGrid& g) {
       return json(s.block > 0 ? s.block : method_default_block(g, s.method));
     }},
    {"alpha",
     "alpha",
     {A::DM, A::DB},
     true,
     true,
     "A",
     fmt_num(kDefaultAlpha),
     "Regularisation alpha >= 0 of the disparity estimation (eq. 16); 0 is the plain model.",
     read_alpha,
     [](const RenderSettings& s, const LensletGrid&) { return json(s.alpha); }},
    {"wsp",
     "wsp",
     {A::DB},
     false,
     true,
     "F",
     fmt_num(kDefaultWsp),
     "Window size percentage, a factor 1..64: each window is its patch size times WSP, rounded "
     "down to odd.",
     read_wsp,
     [](const RenderSettings& s, const LensletGrid&) { return json(s.wsp); }},
    {"sigma",
     "sigma",
     {A::SSPB, A::DB},
     false,
     true,
     "S|SX,SY",
     fmt_num(kDefaultSigma),
     "Gaussian sigma of the blending window, > 0: S for both axes or SX,SY.",
     read_sigma,
     [](const RenderSettings& s, const LensletGrid&) {
       return json::array({s.sigma_x, s.sigma_y});
     }},
    {"max-disparity",
     "max_disparity",
     {A::DM, A::DB},
     true,
     false,
     "N|all",
     "all (every candidate, the spec)",
     "Search disparities 0..N only: faster, but CHANGES the map wherever the scene has larger "
     "disparities.",
     read_max_disparity,
     [](const RenderSettings& s, const LensletGrid&) {
       return s.max_disparity < 0 ? json("all") : json(s.max_disparity);
     }},
    {"subpixel",
     "subpixel",
     {A::DM, A::DB},
     false,
     false,
     "on|off",
     "off (the spec's whole-pixel patches)",
     "Patches of the map's sub-pixel K, each MI magnified by M/Ks about its block centre "
     "(docs/subpixel-rendering.md); needs --method robust.",
     read_subpixel,
     [](const RenderSettings& s, const LensletGrid&) { return json(s.subpixel ? "on" : "off"); }},
    {"region",
     "region",
     {A::DM, A::DB},
     false,
     false,
     "R,C,H,W|all",
     "all",
     "Render only the cells of the HxW micro images from MI (R, C): the same pixels as that part "
     "of the whole rendering (docs/subpixel-rendering.md).",
     read_region,
     [](const RenderSettings& s, const LensletGrid&) {
       const CellRegion& r = s.region;
       return r.whole() ? json("all")
                        : json(std::to_string(r.row) + "," + std::to_string(r.col) + "," +
                               std::to_string(r.rows) + "," + std::to_string(r.cols));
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
    s += (i == 0                       ? ""
          : i + 1 == algorithms.size() ? " and "
                                       : ", ") +
         algorithm_name(algorithms[i]);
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
