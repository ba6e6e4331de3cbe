// Raytrix XML calibrations (<RayCalibData>): docs/camera-format.md,
// "Raytrix XML". pugixml parses; every field is checked here.
#include <cmath>
#include <numbers>
#include <pugixml.hpp>
#include <string>

#include "lfview/render/calibration_file.hpp"
#include "lfview/render/lattice.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/numbers.hpp"

namespace lf {
namespace {

std::string trimmed(const char* s) {
  std::string t(s);
  const size_t a = t.find_first_not_of(" \t\r\n"), b = t.find_last_not_of(" \t\r\n");
  return a == std::string::npos ? "" : t.substr(a, b - a + 1);
}

// The one child `name` of `node`: missing or repeated is an error naming its path.
pugi::xml_node only_child(pugi::xml_node node, const char* name, const std::string& path,
                          const std::string& source, const char* meaning) {
  pugi::xml_node c = node.child(name);
  if (!c) throw InputError(source + ": " + path + name + ": missing (" + meaning + ")");
  if (c.next_sibling(name))
    throw InputError(source + ": " + path + name + ": given twice; a calibration has one");
  return c;
}

double number_child(pugi::xml_node node, const char* name, const std::string& path,
                    const std::string& source, const char* meaning, const NumberRange& range) {
  const pugi::xml_node c = only_child(node, name, path, source, meaning);
  const std::string value = trimmed(c.child_value());
  if (value.empty()) throw InputError(source + ": " + path + name + ": empty (" + meaning + ")");
  return parse_number(source + ": " + path + name, value, range);
}

}  // namespace

Camera read_raytrix_xml(const std::string& text, const std::string& source, ImageSize image) {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!parsed)
    throw InputError(source + ": not valid XML (" + parsed.description() + " at byte " +
                     std::to_string(parsed.offset) + ")");
  const pugi::xml_node root = doc.child("RayCalibData");
  if (!root)
    throw InputError(source +
                     ": RayCalibData: missing; an XML camera file must be a Raytrix calibration "
                     "(<RayCalibData>)");
  const std::string at = "RayCalibData/";
  const NumberRange pixels{-65535, 65535};
  Lattice l;
  l.layout = GridLayout::Hexagonal;
  l.stagger = Stagger::Rows;
  const double d = number_child(root, "diameter", at, source, "the micro-lens diameter in pixels",
                                NumberRange{1, 65535});
  regular_hex_pitch(Stagger::Rows, d, l.pitch_x, l.pitch_y);
  // Raytrix turns counter-clockwise with y up: lfview's sign is the opposite.
  const double rho = number_child(root, "rotation", at, source, "the grid rotation in radians",
                                  NumberRange{-4 * std::numbers::pi, 4 * std::numbers::pi});
  l.rotation = -rho * 180 / std::numbers::pi;
  const pugi::xml_node offset =
      only_child(root, "offset", at, source, "the central MI's offset from the image centre");
  const double ox = number_child(offset, "x", at + "offset/", source, "pixels, right", pixels);
  const double oy = number_child(offset, "y", at + "offset/", source, "pixels, up", pixels);
  l.centre = {(image.width - 1) / 2.0 + ox, (image.height - 1) / 2.0 - oy};
  int types = 0, seen_ids = 0, seen_steps = 0;
  for (pugi::xml_node t = root.child("lens_type"); t; t = t.next_sibling("lens_type")) {
    ++types;
    const std::string id_text = trimmed(t.attribute("id").value());
    const std::string path = at + "lens_type[id=" + id_text + "]/";
    const long long id = parse_integer(source + ": " + at + "lens_type id", id_text, 0, 2);
    if (seen_ids & (1 << id))
      throw InputError(source + ": " + path + ": lens type " + id_text + " given twice");
    seen_ids |= 1 << id;
    const pugi::xml_node o = only_child(t, "offset", path, source, "its lattice offset x, y");
    const double x = number_child(o, "x", path + "offset/", source, "lattice steps", pixels);
    const double y = number_child(o, "y", path + "offset/", source, "lattice steps", pixels);
    // TLCT's reading: type `id` lies round(x + y) pattern steps along the
    // central MI's row.
    const int step = int(((std::lround(x + y) % 3) + 3) % 3);
    if (seen_steps & (1 << step))
      throw InputError(source + ": " + path +
                       "offset: puts two lens types on the same MIs (steps along the row, "
                       "round(x + y) mod 3, must differ)");
    seen_steps |= 1 << step;
    l.types_from_centre[step] = int(id);
  }
  if (types != 0 && types != 3)
    throw InputError(source + ": " + at + "lens_type: " + std::to_string(types) +
                     " given; a multi-focus calibration has 3 (ids 0, 1, 2), a single-focus one "
                     "none");
  l.lens_types = types == 3 ? 3 : 1;
  l.flip = false;  // Raytrix cameras are Galilean: micro images upright
  return lattice_camera(l, image.width, image.height, source);
}

}  // namespace lf
