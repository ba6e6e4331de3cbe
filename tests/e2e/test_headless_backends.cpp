// `--backend auto|egl|osmesa` end to end: each back end draws the viewer (the
// same picture), auto falls back from a missing EGL to OSMesa, and a missing
// back end is one line and exit 3 on shot and vote --script. "Missing" is
// played by pointing LFVIEW_EGL_LIBRARY / LFVIEW_OSMESA_LIBRARY at no file.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

#include "support/run_command.hpp"
#include "support/vote_fixture.hpp"

namespace {

// Sets an environment variable for one scope (run_lfview's child inherits it).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) had_ = true, old_ = old;
    setenv(name, value, 1);
  }
  ~ScopedEnv() { had_ ? setenv(name_, old_.c_str(), 1) : unsetenv(name_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

constexpr const char* kNoFile = "/nonexistent/libmissing.so";

size_t lines(const std::string& s) {
  return size_t(std::count(s.begin(), s.end(), '\n'));
}

}  // namespace

TEST_CASE("shot --backend: egl and osmesa each draw the viewer, pixel for pixel the same") {
  const std::string dir = lftest::scratch_dir("backend_same");
  const ScopedEnv software("LIBGL_ALWAYS_SOFTWARE", "1");  // llvmpipe on both, as the references
  const auto osmesa = lftest::run_lfview(
      {"shot", "--backend", "osmesa", "--tab", "sspb", "--size", "320x200", "-o", dir + "/o.png"});
  INFO(osmesa.err);
  REQUIRE(osmesa.exit_code == 0);
  CHECK(osmesa.out.find("320x200 shot on osmesa") != std::string::npos);
  const auto egl = lftest::run_lfview({"shot", "--backend", "egl", "--tab", "sspb", "--size",
                                       "320x200", "-o", dir + "/e.png", "--reference",
                                       dir + "/o.png", "--threshold", "0", "--ceiling", "0"});
  INFO(egl.err);
  CHECK(egl.exit_code == 0);
  CHECK(egl.out.find("320x200 shot on egl") != std::string::npos);
  const auto automatic =
      lftest::run_lfview({"shot", "--size", "320x200", "-o", dir + "/a.png"});  // auto: egl first
  CHECK(automatic.out.find("shot on egl") != std::string::npos);
}

TEST_CASE("shot --backend: an unknown name is bad input naming the valid ones") {
  const auto r = lftest::run_lfview_expecting_one_line_error(
      {"shot", "--backend", "glx", "-o", lftest::scratch_dir("backend_bad") + "/a.png"});
  CHECK(r.err.find("--backend 'glx': expected auto, egl or osmesa") != std::string::npos);
}

TEST_CASE("shot --backend: a missing library is 'platform unavailable', exit 3, one line") {
  const std::string dir = lftest::scratch_dir("backend_missing");
  {
    const ScopedEnv no_egl("LFVIEW_EGL_LIBRARY", kNoFile);
    const auto r = lftest::run_lfview({"shot", "--backend", "egl", "-o", dir + "/e.png"});
    CHECK(r.exit_code == 3);
    CHECK(r.err.find(std::string("lfview shot: platform unavailable: --backend egl: cannot load ") +
                     kNoFile + " (install libegl1)") == 0);
    CHECK(r.err.find("(valid: auto, egl or osmesa)\n") != std::string::npos);
    CHECK(lines(r.err) == 1);
    // auto falls back to OSMesa.
    const auto fallback = lftest::run_lfview({"shot", "--size", "320x200", "-o", dir + "/a.png"});
    CHECK(fallback.exit_code == 0);
    CHECK(fallback.out.find("shot on osmesa") != std::string::npos);
    const ScopedEnv no_osmesa("LFVIEW_OSMESA_LIBRARY", kNoFile);
    const auto neither = lftest::run_lfview({"shot", "-o", dir + "/n.png"});
    CHECK(neither.exit_code == 3);
    CHECK(neither.err.find("lfview shot: platform unavailable: no headless OpenGL 3.3 (--backend "
                           "auto, valid "
                           "auto, egl or osmesa): egl: cannot load") == 0);
    CHECK(neither.err.find("; osmesa: cannot load") != std::string::npos);
    CHECK(lines(neither.err) == 1);
  }
  const ScopedEnv no_osmesa("LFVIEW_OSMESA_LIBRARY", kNoFile);
  const auto r = lftest::run_lfview({"shot", "--backend", "osmesa", "-o", dir + "/o.png"});
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("(install libosmesa6)") != std::string::npos);
  CHECK(lines(r.err) == 1);
}

TEST_CASE("shot --backend egl: libEGL without Mesa's vendor library names what to install") {
  // libglvnd with no vendor lists no platforms: what a machine without libegl-mesa0 looks like.
  const ScopedEnv no_vendor("__EGL_VENDOR_LIBRARY_FILENAMES", kNoFile);
  const auto r = lftest::run_lfview(
      {"shot", "--backend", "egl", "-o", lftest::scratch_dir("backend_vendor") + "/e.png"});
  CHECK(r.exit_code == 3);
  CHECK(r.err ==
        "lfview shot: platform unavailable: --backend egl: EGL has no surfaceless platform "
        "(EGL_MESA_platform_surfaceless; install libegl-mesa0) (valid: auto, egl or osmesa)\n");
}

TEST_CASE("vote --script --backend: runs on each back end, a missing one is exit 3, no votes") {
  const auto f = lftest::make_vote_fixture("backend_vote");
  const std::string script = f.dir + "/s.txt";
  std::ofstream(script) << "key Enter\nwait 700\nvote 1\nwait 500\n";
  for (const char* backend : {"egl", "osmesa"}) {
    const auto r = lftest::run_lfview({"vote", f.session_path, "--script", script, "--size",
                                       "640x360", "--participant", backend, "--backend", backend});
    INFO(backend << ": " << r.err);
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("1 votes saved") != std::string::npos);
  }
  const ScopedEnv no_osmesa("LFVIEW_OSMESA_LIBRARY", kNoFile);
  const auto r = lftest::run_lfview(
      {"vote", f.session_path, "--script", script, "--participant", "P7", "--backend", "osmesa"});
  CHECK(r.exit_code == 3);
  CHECK(r.err.find("lfview vote: platform unavailable: --backend osmesa: cannot load") == 0);
  CHECK(lines(r.err) == 1);
  CHECK(lftest::read_text(f.votes_path).find("P7,") == std::string::npos);
}

TEST_CASE("vote --backend without --script is an error: the kiosk draws in a window") {
  const auto f = lftest::make_vote_fixture("backend_vote_window");
  const auto r =
      lftest::run_lfview_expecting_one_line_error({"vote", f.session_path, "--backend", "egl"});
  CHECK(r.err.find("--backend applies to --script runs only") != std::string::npos);
}
