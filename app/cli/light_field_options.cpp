#include "cli/light_field_options.hpp"

#include "cli/number_options.hpp"
#include "lfview/util/error.hpp"

namespace lfapp {

void add_camera_options(CLI::App* cmd, LightFieldOptions& o, const std::string& whose) {
  cmd->add_option("--camera", o.source.camera_file,
                  "Camera file of " + whose +
                      ": lfview's (docs/camera-format.md), a Raytrix XML calibration or a TLCT "
                      "calib.cfg, told apart by content. Default: NAME.camera.json beside the "
                      "image when it exists.")
      ->type_name("FILE");
  cmd->add_option("--mi", o.source.pitch,
                  "Micro-image pitch of " + whose +
                      " in pixels, P or PxQ (x by y), fractional allowed (74.56x74.47). Required "
                      "unless a camera file gives it; the demo's is its MI size.")
      ->type_name("P|PxQ");
  cmd->add_option("--offset", o.source.origin,
                  "Grid origin X,Y in pixels of " + whose +
                      ": top-left of MI (0,0), >= 0. Default the camera file's, or 0,0.")
      ->type_name("X,Y");
  cmd->add_option("--layout", o.source.layout,
                  "Micro-lens layout of " + whose +
                      ": rectangular or hexagonal (docs/hexagonal-and-rotated-grids.md). With "
                      "hexagonal, --mi D is the lens diameter (regular array). Default the "
                      "camera file's, or rectangular.")
      ->type_name("rectangular|hexagonal");
  cmd->add_option("--stagger", o.source.stagger,
                  "Hexagonal grids: which lines are staggered by half a pitch, rows or columns. "
                  "Default the camera file's, or rows.")
      ->type_name("rows|columns");
  cmd->add_option("--shifted", o.source.shifted,
                  "Hexagonal grids: whether the odd or the even rows (columns) are the shifted "
                  "ones (+half a pitch right, or down). Default the camera file's, or odd.")
      ->type_name("odd|even");
  cmd->add_option("--rotation", o.source.rotation,
                  "Grid rotation of " + whose +
                      " in degrees, -45..45, positive clockwise as displayed. Default the "
                      "camera file's, or 0.")
      ->type_name("DEG");
  cmd->add_flag("--flip", o.flip,
                "Keplerian camera: every MI upside down (patches rotated 180 degrees), for every "
                "algorithm. Default the camera file's, or off.");
  cmd->add_flag("--no-flip", o.no_flip, "Not flipped, whatever the camera file says.");
  integer_in(cmd->add_option("--max-pixels", o.source.max_pixels,
                             "Refuse images with more pixels than this. Default 2^28."),
             1, 1000000000000)
      ->type_name("N");
}

void add_light_field_options(CLI::App* cmd, LightFieldOptions& o) {
  cmd->add_option("FILE", o.source.path,
                  "Lenslet image (PNG 8/16-bit, JPEG, BMP, TGA), or 'demo' for the embedded one.")
      ->required()
      ->type_name("");
  add_camera_options(cmd, o, "the light field");
}

lf::LightFieldSource light_field_source(const LightFieldOptions& o) {
  if (o.flip && o.no_flip) throw lf::InputError("--flip and --no-flip: give one of them");
  lf::LightFieldSource s = o.source;
  if (o.flip) s.flip = true;
  if (o.no_flip) s.flip = false;
  return s;
}

lf::LightField open_light_field(const LightFieldOptions& o) {
  return lf::open_light_field(light_field_source(o));
}

}  // namespace lfapp
