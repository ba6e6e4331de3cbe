// The real focused-plenoptic image of ../shared/data/real (its README gives
// the grid: fractional pitch 74.56 x 74.47, origin 1.25, 71, Keplerian flip).
// Read from ../shared, never committed.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

#include "lfview/image/image_io.hpp"
#include "lfview/render/algorithms.hpp"
#include "support/run_command.hpp"

namespace {

// How much larger the colour steps across patch borders are than the steps
// inside patches. A coherent SSP rendering joins its patches with steps like
// its own texture (ratio near 2 on this JPEG); patches taken from the wrong
// places or the wrong way round make the borders jump.
double seam_ratio(const lf::ImageF& im, int P) {
  double border = 0, inside = 0;
  long nb = 0, ni = 0;
  auto step = [&](int x0, int y0, int x1, int y1) {
    double d = 0;
    for (int c = 0; c < 3; ++c) d += std::fabs(im.at(x1, y1, c) - im.at(x0, y0, c));
    return d;
  };
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x + 1 < im.width; ++x)
      (x % P == P - 1 ? (++nb, border) : (++ni, inside)) += step(x, y, x + 1, y);
  for (int y = 0; y + 1 < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      (y % P == P - 1 ? (++nb, border) : (++ni, inside)) += step(x, y, x, y + 1);
  return (border / nb) / (inside / ni);
}

struct RealFixture {
  lf::LightField lf;
  bool present = false;
  RealFixture() {
    const std::string path = lftest::shared_path("data/real/plenopticjs-253a-crop.jpg");
    present = std::filesystem::exists(path);
    if (present) lf.image = lf::load_image(path);
  }
  double seam(double px, double py, bool flip) {
    lf.grid = lf::LensletGrid(lf.image.width(), lf.image.height(), {px, py, 1.25, 71.0});
    lf::RenderSettings s;
    s.algorithm = lf::Algorithm::SSP;
    s.patch = 9;
    lf.flip = flip;  // the camera's
    return seam_ratio(lf::render(lf, s), 9);
  }
};

}  // namespace

TEST_CASE(
    "real lenslet image: SSPB with --flip and the fractional pitch renders a coherent picture") {
  RealFixture f;
  REQUIRE_MESSAGE(f.present, "../shared/data/real/plenopticjs-253a-crop.jpg is missing");
  f.lf.grid = lf::LensletGrid(f.lf.image.width(), f.lf.image.height(), {74.56, 74.47, 1.25, 71.0});
  CHECK(f.lf.grid.cols() == 35);
  CHECK(f.lf.grid.rows() == 38);
  lf::RenderSettings s;
  s.algorithm = lf::Algorithm::SSPB;
  s.patch = 9;
  f.lf.flip = true;
  const lf::ImageF out = lf::render(f.lf, s);
  CHECK(out.width == 35 * 9);
  CHECK(out.height == 38 * 9);
  double sum = 0, sum2 = 0;
  long not_finite = 0;
  for (float v : out.pixels) {
    not_finite += !std::isfinite(v);
    sum += v, sum2 += double(v) * v;
  }
  CHECK(not_finite == 0);
  const double mean = sum / out.pixels.size(),
               sd = std::sqrt(sum2 / out.pixels.size() - mean * mean);
  CHECK(mean > 0.3);  // the usable part of each MI, not the dark gaps
  CHECK(sd > 0.1);    // a picture, not a flat field

  // The same geometry rendered without blending, so that borders can be seen.
  const double good = f.seam(74.56, 74.47, true);
  const double no_flip = f.seam(74.56, 74.47, false);
  const double pitch73 = f.seam(73, 73, true), pitch76 = f.seam(76, 76, true);
  MESSAGE("seam ratios: grid of the README " << good << ", without flip " << no_flip
                                             << ", pitch 73 " << pitch73 << ", pitch 76 " << pitch76
                                             << ", pitch 74 " << f.seam(74, 74, true));
  CHECK(good < 0.6 * no_flip);  // upside-down patches do not join
  CHECK(good < 0.75 * pitch73);
  CHECK(good < 0.75 * pitch76);
}

TEST_CASE("real lenslet image: the CLI renders it with a fractional pitch") {
  const std::string path = lftest::shared_path("data/real/plenopticjs-253a-crop.jpg");
  REQUIRE(std::filesystem::exists(path));
  const std::string out = lftest::scratch_dir("real_cli") + "/sspb.png";
  const auto r = lftest::run_lfview({"render", path, "--mi", "74.56x74.47", "--offset", "1.25,71",
                                     "--flip", "--algo", "sspb", "--ps", "9", "-o", out});
  CHECK(r.exit_code == 0);
  CHECK(lf::load_image(out).width() == 315);
}
