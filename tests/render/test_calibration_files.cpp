// Calibration files --camera FILE reads besides lfview's own (docs/
// camera-format.md): Raytrix XML and TLCT calib.cfg in both layouts, read from
// small files of our own (tests/render/calibration/), each MI centre checked
// against the file's own definition; wrong, missing and contradictory fields
// are one line naming the field, exit status 2.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>
#include <regex>

#include "lfview/render/calibration_file.hpp"
#include "lfview/util/error.hpp"
#include "support/input_error.hpp"
#include "support/run_command.hpp"

namespace {

std::string file(const std::string& name) {
  return std::string(LFVIEW_SOURCE_DIR) + "/tests/render/calibration/" + name;
}

const lf::ImageSizeSource k640 = [] { return lf::ImageSize{640, 480}; };

using lftest::error_of;

// The MI of the grid whose centre is nearest p, and how far it is.
struct Nearest {
  int i = -1, j = -1;
  double distance = 1e9;
};
Nearest nearest_mi(const lf::LensletGrid& g, lf::PointD p) {
  Nearest n;
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j) {
      const lf::PointD c = g.mi_centre(i, j);
      const double d = std::hypot(c.x - p.x, c.y - p.y);
      if (d < n.distance) n = {i, j, d};
    }
  return n;
}

std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  return std::regex_replace(text, std::regex(from), to);
}

}  // namespace

TEST_CASE("calibration files: told apart by content") {
  CHECK(lf::camera_file_kind("\xEF\xBB\xBF  {\"lfview_camera\": 1}") == lf::CameraFileKind::Lfview);
  CHECK(lf::camera_file_kind("\n<?xml version=\"1.0\"?><RayCalibData/>") ==
        lf::CameraFileKind::RaytrixXml);
  CHECK(lf::camera_file_kind("MIDiameter: 30\n") == lf::CameraFileKind::TlctCfg);
  CHECK(error_of([] {
          lf::read_camera_text("hello", "x", k640);
        }).find("x: not a camera file lfview reads") == 0);
}

TEST_CASE("calibration files: Raytrix XML, three lens types, turned by pi/2") {
  const lf::Camera c = lf::load_any_camera_file(file("raytrix-multifocus.xml"), k640);
  CHECK(c.grid.hexagonal());
  // rotation pi/2 + 0.0025 rad: columns staggered, the rest turned back.
  CHECK(c.grid.stagger == lf::Stagger::Columns);
  CHECK(c.grid.rotation == doctest::Approx(-(1.5733 - M_PI / 2) * 180 / M_PI));
  CHECK(c.grid.pitch_y == doctest::Approx(23.2));
  CHECK_FALSE(c.flip);
  const lf::LensletGrid g(640, 480, c.grid);
  // The central MI: offset (-10.7, 4.66) from the image centre, y up.
  const lf::PointD centre{319.5 - 10.7, 239.5 - 4.66};
  const Nearest n = nearest_mi(g, centre);
  CHECK(n.distance < 1e-6);
  CHECK(g.lens_type(n.i, n.j) == 0);  // lens type 0: offset (0, 0)
  // One pattern step along Raytrix's row (its x axis, turned by rho, y up) is
  // type 1 (offset x + y = 1), one step back type 2 (-1).
  const double rho = 1.5733;
  const lf::PointD ahead{centre.x + 23.2 * std::cos(rho), centre.y - 23.2 * std::sin(rho)};
  const lf::PointD back{centre.x - 23.2 * std::cos(rho), centre.y + 23.2 * std::sin(rho)};
  const Nearest a = nearest_mi(g, ahead), b = nearest_mi(g, back);
  CHECK(a.distance < 1e-6);
  CHECK(b.distance < 1e-6);
  CHECK(g.lens_type(a.i, a.j) == 1);
  CHECK(g.lens_type(b.i, b.j) == 2);
  // Neighbours across the rows (60 degrees off) have the third type of their pair.
  const lf::PointD across{centre.x + 23.2 * std::cos(rho + M_PI / 3),
                          centre.y - 23.2 * std::sin(rho + M_PI / 3)};
  const Nearest x = nearest_mi(g, across);
  CHECK(x.distance < 1e-6);
  CHECK(g.lens_type(x.i, x.j) == 2);  // two steps per line and half pitch forward
}

TEST_CASE("calibration files: Raytrix XML, one lens type, a small rotation") {
  const lf::Camera c = lf::load_any_camera_file(file("raytrix-single.xml"), k640);
  CHECK(c.grid.stagger == lf::Stagger::Rows);
  CHECK(c.grid.rotation == doctest::Approx(-0.01 * 180 / M_PI));
  CHECK(c.grid.lens_types == 1);
  const lf::LensletGrid g(640, 480, c.grid);
  CHECK(nearest_mi(g, {319.5 + 2.5, 239.5 + 1.25}).distance < 1e-6);
  // A Raytrix calibration needs its image: its offset is from the image centre.
  CHECK(error_of([] {
          lf::load_any_camera_file(file("raytrix-single.xml"), nullptr);
        }).find("open it with its image") != std::string::npos);
}

TEST_CASE("calibration files: TLCT offset layout (TLCT's centre and lens types)") {
  const lf::Camera c = lf::load_any_camera_file(file("tlct-offset.cfg"), k640);
  CHECK(c.grid.stagger == lf::Stagger::Rows);
  CHECK(c.grid.rotation == 0);
  CHECK(c.flip);  // IsKepler: 1
  CHECK(c.grid.lens_types == 3);
  const lf::LensletGrid g(640, 480, c.grid);
  // TLCT: the central MI at (W/2 + X, H/2 - Y).
  CHECK(nearest_mi(g, {320 + 3.5, 240 + 2.25}).distance < 1e-6);
  // TLCT's MI (0, 0) (first row at least half a row spacing in, first MI at
  // least a radius in) is type 0, the next one in its row type 1, and row 1
  // (shifted right here) starts with type 2.
  const double line = 35 * std::sqrt(3.0) / 2;
  const Nearest t00 = nearest_mi(g, {26, 242.25 - 7 * line});
  const Nearest t01 = nearest_mi(g, {61, 242.25 - 7 * line});
  const Nearest t10 = nearest_mi(g, {43.5, 242.25 - 6 * line});
  CHECK(t00.distance < 1e-6);
  CHECK(t10.distance < 1e-6);
  CHECK(g.lens_type(t00.i, t00.j) == 0);
  CHECK(g.lens_type(t01.i, t01.j) == 1);
  CHECK(g.lens_type(t10.i, t10.j) == 2);
}

TEST_CASE("calibration files: TLCT four-corner layout, pitch and rotation from the corners") {
  const lf::Camera c = lf::load_any_camera_file(file("tlct-corners.cfg"), k640);
  CHECK(c.grid.rotation == doctest::Approx(0.4).epsilon(1e-4));
  CHECK(c.grid.pitch_x == doctest::Approx(30).epsilon(1e-4));
  CHECK(c.grid.pitch_y == doctest::Approx(15 * std::sqrt(3.0)).epsilon(1e-4));
  CHECK_FALSE(c.flip);  // IsKepler: 0
  const lf::LensletGrid g(640, 480, c.grid);
  for (lf::PointD corner : {lf::PointD{20.3, 18.7}, lf::PointD{590.286, 22.679},
                            lf::PointD{17.398, 434.382}, lf::PointD{587.384, 438.361}})
    CHECK(nearest_mi(g, corner).distance < 0.01);
}

TEST_CASE("calibration files: MLADirection 1 staggers columns in both layouts") {
  const std::string offset = lftest::read_text(file("tlct-offset.cfg"));
  const lf::Camera c =
      lf::read_camera_text(edited(offset, "MLADirection: +0", "MLADirection: 1"), "x", k640);
  CHECK(c.grid.stagger == lf::Stagger::Columns);
  CHECK(nearest_mi(lf::LensletGrid(640, 480, c.grid), {323.5, 242.25}).distance < 1e-6);
  // Corners of a columns-staggered lattice: the first column runs down from
  // the left-top MI to the left-bottom one, in steps of the diameter.
  const std::string corners =
      "LensletWidth: 640\nLensletHeight: 480\nMIDiameter: 30\nMLADirection: 1\n"
      "LeftTopMICenterX: 20\nLeftTopMICenterY: 25\nRightTopMICenterX: 20.5\n"
      "RightTopMICenterY: 25.3\nLeftBottomMICenterX: 20\nLeftBottomMICenterY: 445\n";
  const std::string right_top = std::to_string(20 + 20 * 15 * std::sqrt(3.0));
  const std::string cols =
      edited(edited(corners, "RightTopMICenterX: 20.5", "RightTopMICenterX: " + right_top),
             "RightTopMICenterY: 25.3", "RightTopMICenterY: 25") +
      "RightBottomMICenterX: " + right_top + "\nRightBottomMICenterY: 445\n";
  const lf::Camera k = lf::read_camera_text(cols, "x", k640);
  CHECK(k.grid.stagger == lf::Stagger::Columns);
  CHECK(k.grid.pitch_y == doctest::Approx(30));
  CHECK(k.grid.rotation == doctest::Approx(0).epsilon(1e-9));
}

TEST_CASE("calibration files: each wrong, missing or contradictory field is named") {
  const std::string xml = lftest::read_text(file("raytrix-multifocus.xml"));
  const std::string cfg = lftest::read_text(file("tlct-offset.cfg"));
  const std::string corners = lftest::read_text(file("tlct-corners.cfg"));
  struct Case {
    std::string text, expected;
  };
  const Case cases[] = {
      {edited(xml, "23.2", "-4"), "x: RayCalibData/diameter -4: must be"},
      {edited(xml, "<diameter units=\"pix\">23.2</diameter>", ""),
       "x: RayCalibData/diameter: missing"},
      {edited(xml, "1.5733", "1.5733</rotation><rotation>0"),
       "x: RayCalibData/rotation: given twice"},
      {edited(xml, "<x>-10.7</x>", "<x>left</x>"), "x: RayCalibData/offset/x left: must be"},
      {edited(xml, "id=\"2\"", "id=\"1\""),
       "x: RayCalibData/lens_type[id=1]/: lens type 1 given twice"},
      {edited(xml, "<x>-1</x>", "<x>1</x>"),
       "x: RayCalibData/lens_type[id=2]/offset: puts two lens types"},
      {"<Calib/>", "x: RayCalibData: missing"},
      {"<RayCalibData>", "x: not valid XML"},
      {edited(cfg, "MIDiameter: +35.0", "MIDiameter: wide"), "x: MIDiameter wide: must be"},
      {edited(cfg, "LensletWidth: +640", "LensletWidth: 700"),
       "x: LensletWidth 700: contradicts the image"},
      {edited(cfg, "CentralMIOffsetY: +-2.25\n", ""), "x: CentralMIOffsetY: missing"},
      {edited(cfg, "MLADirection: +0", "MLADirection: 2"), "x: MLADirection 2: must be"},
      {edited(cfg, "IsMultiFocus: +1", "IsMultiFocus: 0"),
       "x: NearFocalLenType: names a lens type"},
      {cfg + "MIDiameter: 36\n", "x: MIDiameter: given twice"},
      {cfg + "LeftTopMICenterX: 3\n", "x: CentralMIOffsetX: contradicts the corner MIs"},
      {edited(cfg, "LensletHeight: +480\n", ""), "x: LensletHeight: missing"},
      {edited(edited(cfg, "LensletWidth: +640", "LensletWidth: 60000"), "LensletHeight: +480",
              "LensletHeight: 60000"),
       "x: LensletWidth x LensletHeight 60000x60000: more than the 268435456 pixels"},
      {edited(corners, "RightBottomMICenterX: 587.384", "RightBottomMICenterX: 560"),
       "x: RightBottomMICenterX: contradicts the other three corners"},
      {edited(corners, "LeftBottomMICenterY: 434.382\n", ""), "x: LeftBottomMICenterY: missing"},
      {edited(corners, "RightTopMICenterX: 590.286", "RightTopMICenterX: 25"),
       "x: RightTopMICenterX: the corner MIs of the first line"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.expected);
    const std::string e = error_of([&] { lf::read_camera_text(c.text, "x", k640); });
    CHECK(e.find(c.expected) == 0);
    CHECK(e.find('\n') == std::string::npos);
  }
}

TEST_CASE("calibration files: --camera reads each kind, a bad field is exit 2, one line") {
  const std::string dir = lftest::scratch_dir("calibration_cli");
  const std::string png = dir + "/lf.png";
  CHECK(lftest::run_lfview({"synth", "plane", "-q", "--mi", "32", "--grid", "15x20", "-o", png})
            .exit_code == 0);  // 640 x 480
  for (const char* name : {"raytrix-multifocus.xml", "tlct-offset.cfg", "tlct-corners.cfg"}) {
    CAPTURE(name);
    const lftest::CommandResult r = lftest::run_lfview({"info", png, "--camera", file(name)});
    CHECK(r.exit_code == 0);
    CHECK(r.out.find("layout:      hexagonal") != std::string::npos);
  }
  lftest::write_text(dir + "/bad.cfg", edited(lftest::read_text(file("tlct-offset.cfg")),
                                              "MIDiameter: +35.0\n", "MIDiameter: 0\n"));
  const lftest::CommandResult r =
      lftest::run_lfview_expecting_one_line_error({"info", png, "--camera", dir + "/bad.cfg"});
  CHECK(r.err.find("MIDiameter 0: must be") != std::string::npos);
  // The lens-type map of a multi-focus camera, and the camera saved as lfview's.
  CHECK(lftest::run_lfview({"info", png, "--camera", file("tlct-offset.cfg"), "--lens-types",
                            dir + "/types.csv", "--save-camera", dir + "/lf.camera.json"})
            .exit_code == 0);
  const std::string types = lftest::read_text(dir + "/types.csv");
  CHECK(types.rfind("0,1,2,0,1,2", 0) == 0);
  CHECK(lftest::run_lfview({"info", png}).out.find("lens types:  3") != std::string::npos);
}
