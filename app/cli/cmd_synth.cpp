// `lfview synth`: a synthetic light field with its ground truth, from a
// preset or a scene file (docs/scene-format.md).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "cli/commands.hpp"
#include "cli/image_output.hpp"
#include "cli/light_field_options.hpp"
#include "cli/number_options.hpp"
#include "cli/progress.hpp"
#include "cli/scene_options.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/camera.hpp"
#include "lfview/synth/scene_json.hpp"
#include "lfview/synth/synth.hpp"
#include "lfview/util/atomic_file.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct SynthOptions {
  std::string scene;
  SceneOptions size_and_realism;  // --mi, --grid, --noise, --vignetting
  std::string offset;             // X,Y, read by lf::parse_origin as --offset everywhere
  std::vector<std::string> dead;
  long long seed = -1;
  bool flip = false, list = false, quiet = false;
  int bits = 0, channels = 0, scale = 0;
  int png_level = lf::kDefaultPngLevel;
  std::string output;
  std::string layout, stagger, shifted, rotation;  // the camera's (docs/camera-format.md)
  int lens_types = 0;
  bool white = false;
};

std::pair<int, int> parse_dead(const std::string& text) {
  int i = -1, j = -1;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d,%d%c", &i, &j, &tail) != 2)
    throw lf::InputError("--dead '" + text + "': expected ROW,COL of a micro image (e.g. 10,42)");
  return {i, j};
}

// The scene the options describe: a preset sized by --mi/--grid, or a file
// with --mi/--grid overriding its grid; then the realism knobs.
lf::synth::Scene resolve_scene(const SynthOptions& o) {
  lf::synth::Scene s;
  const auto& names = lf::synth::preset_names();
  const bool preset = std::find(names.begin(), names.end(), o.scene) != names.end();
  const SceneOptions& given = o.size_and_realism;
  lf::synth::PresetSize size;
  double py = 0;
  apply_scene_size(given, size, &py);
  if (preset) {
    s = lf::synth::make_preset(o.scene, size);
    if (py > 0) s.grid.pitch_y = py;
  } else {
    if (!std::filesystem::exists(o.scene))
      throw lf::InputError("SCENE '" + o.scene +
                           "': neither a preset (plane, two-planes, portrait, slanted, demo) "
                           "nor an existing scene file");
    lf::require_input_file("SCENE", o.scene);
    s = lf::synth::load_scene(o.scene);
    if (!given.mi.empty()) s.grid.pitch_x = size.mi, s.grid.pitch_y = py;
    if (!given.grid.empty()) s.rows = size.rows, s.cols = size.cols;
  }
  if (!o.offset.empty()) lf::parse_origin(o.offset, s.grid.origin_x, s.grid.origin_y, "--offset");
  lf::GridSpec& g = s.grid;
  if (!o.layout.empty()) g.layout = lf::parse_layout(o.layout);
  if (!o.stagger.empty()) g.stagger = lf::parse_stagger(o.stagger);
  if (!o.shifted.empty()) g.shift_odd = lf::parse_shift_odd(o.shifted);
  if (!g.hexagonal() && (!o.stagger.empty() || !o.shifted.empty()))
    throw lf::InputError(std::string(o.stagger.empty() ? "--shifted" : "--stagger") +
                         ": only for a hexagonal grid (--layout hexagonal)");
  // One --mi number (or a preset's) for a hexagonal grid is its lens diameter.
  if (!o.layout.empty() && g.hexagonal() && (given.mi.empty() || size.mi == py))
    lf::regular_hex_pitch(g.stagger, g.pitch_x, g.pitch_x, g.pitch_y);
  if (!o.rotation.empty()) g.rotation = lf::parse_rotation(o.rotation);
  if (o.lens_types == 3) g.lens_types = 3;
  if (o.seed >= 0) s.seed = uint64_t(o.seed);
  apply_scene_realism(given, s);
  for (const std::string& d : o.dead) s.dead.push_back(parse_dead(d));
  if (o.flip) s.flip = true;
  if (o.bits) s.bits = o.bits;
  if (o.channels) s.channels = o.channels;
  lf::synth::validate(s);
  return s;
}

// The output's name without its image extension (the ground truth gets the
// same extension); "-" is refused: several files go beside the lenslet image.
std::string stem(const std::string& path) {
  if (path == "-")
    throw lf::InputError(
        "-o -: synth writes several files beside its lenslet image; give a file name");
  lf::check_output_name(path);
  return std::filesystem::path(path).replace_extension().string();
}

void list_presets() {
  for (const std::string& n : lf::synth::preset_names())
    std::printf("%-11s %s\n", n.c_str(), lf::synth::preset_description(n).c_str());
}

}  // namespace

void register_synth(CLI::App& app) {
  auto o = std::make_shared<SynthOptions>();
  CLI::App* cmd = app.add_subcommand("synth",
                                     "Generate a synthetic light field with ground truth (K map, "
                                     "textured map, all-in-focus image, sidecar).");
  cmd->add_option(
      "SCENE", o->scene,
      "A preset (plane, two-planes, portrait, slanted, demo; see --list) or a scene file (.json, "
      "docs/scene-format.md).");
  cmd->add_flag("--list", o->list, "List the presets and exit.");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr.");
  add_scene_options(cmd, o->size_and_realism,
                    {"of the light field", "37 for presets, the file's for scene files",
                     "24x32 for presets, the file's for scene files",
                     "0 for presets, the file's for scene files"});
  cmd->add_option("--offset", o->offset,
                  "Grid origin X,Y in pixels (top-left of MI (0,0)), >= 0. Default 0,0.")
      ->type_name("X,Y");
  integer_in(
      cmd->add_option("--seed", o->seed,
                      "Seed of the noise; it also offsets every texture seed (1 keeps them as "
                      "written). Default 1."),
      0, std::numeric_limits<long long>::max());
  cmd->add_option("--dead", o->dead,
                  "A dead micro image ROW,COL, set to black; repeat for more. Default none.");
  cmd->add_flag("--flip", o->flip,
                "Keplerian: every micro image upside down (180 degrees). Default off.");
  cmd->add_option("--bits", o->bits,
                  "Bit depth of the lenslet and ground-truth PNGs, 8 or 16. Default 8.")
      ->check(CLI::IsMember({8, 16}));
  integer_in(cmd->add_option("--channels", o->channels,
                             "Channels: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA. Default 3."),
             1, 4);
  integer_in(
      cmd->add_option("--scale", o->scale,
                      "Ground-truth scale S, output pixels per micro image (1..4096). Default: the "
                      "largest patch size "
                      "in the scene (what DM and DB render at)."),
      1, 4096);
  cmd->add_option(
      "-o,--output", o->output,
      "Lenslet image to write (.png, .tif or .tiff); beside it go NAME-k.csv (K_true), "
      "NAME-textured.csv (1 = textured reference block), NAME-gt.png (all-in-focus at --scale, "
      "in the lenslet image's format) and NAME.json (sidecar); for hexagonal, turned or "
      "multi-focus cameras NAME.camera.json, with --white NAME-white.png.");
  cmd->add_option(
         "--layout", o->layout,
         "Micro-lens layout: rectangular or hexagonal (docs/hexagonal-and-rotated-grids.md); "
         "with hexagonal, --mi D is the lens diameter of a regular array. Default "
         "rectangular.")
      ->type_name("rectangular|hexagonal");
  cmd->add_option("--stagger", o->stagger,
                  "Hexagonal: rows or columns staggered by half a pitch. Default rows.")
      ->type_name("rows|columns");
  cmd->add_option("--shifted", o->shifted,
                  "Hexagonal: the odd or the even rows (columns) are shifted. Default odd.")
      ->type_name("odd|even");
  cmd->add_option("--rotation", o->rotation,
                  "Grid rotation in degrees, -45..45, clockwise as displayed; the grid turns about "
                  "--offset, which must leave room. Default 0.")
      ->type_name("DEG");
  integer_in(cmd->add_option("--lens-types", o->lens_types,
                             "1, or 3 for a multi-focus array (types 0, 1, 2 in Raytrix's "
                             "pattern; written to the camera file). Default 1."),
             1, 3)
      ->check(CLI::IsMember({1, 3}));
  cmd->add_flag("--white", o->white,
                "Also write NAME-white.png: the camera's white image (a uniform white scene "
                "with the vignetting and dead MIs, no noise).");
  add_png_level_option(cmd, o->png_level);
  cmd->callback([o] {
    if (o->list) return list_presets();
    if (o->scene.empty())
      throw lf::InputError("SCENE is required: a preset name (see --list) or a scene file");
    if (o->output.empty()) throw lf::InputError("-o is required: the lenslet PNG to write");
    const std::string base = stem(o->output);
    lf::require_output_file("-o", o->output);
    const std::string gt_path =
        base + "-gt" + std::filesystem::path(o->output).extension().string();
    // The four files beside it, before any work: a problem is one line.
    for (const std::string& beside :
         {base + "-k.csv", base + "-textured.csv", gt_path, base + ".json"})
      lf::require_output_file("-o (" + std::filesystem::path(beside).filename().string() + ")",
                              beside);
    const lf::SaveOptions save{o->png_level};
    const lf::synth::Scene scene = resolve_scene(*o);
    const int scale = o->scale > 0 ? o->scale : lf::synth::max_patch(scene);
    Progress progress("synth", o->quiet);
    progress.stage("lenslet image " + std::to_string(lf::synth::image_width(scene)) + "x" +
                   std::to_string(lf::synth::image_height(scene)));
    const lf::synth::SynthResult r = lf::synth::generate(scene, progress.share());
    progress.stage("ground truth at scale " + std::to_string(scale));
    const lf::ImageF truth = lf::synth::render_all_in_focus(scene, scale, progress.share());
    progress.stage("writing " + o->output + " and its ground truth");
    const lf::synth::GroundTruth& gt = r.truth;
    std::vector<int> textured(gt.textured.begin(), gt.textured.end());
    const int textured_count = int(std::count(textured.begin(), textured.end(), 1));

    nlohmann::json side = lf::synth::scene_to_json(scene);
    auto name = [](const std::string& p) { return std::filesystem::path(p).filename().string(); };
    side["generated"] = {
        {"by", "lfview synth"},
        {"scene", o->scene},
        {"image", {r.lf.image.width(), r.lf.image.height()}},
        {"mi_block", {r.lf.grid.mi_width(), r.lf.grid.mi_height()}},
        {"lenslet", name(o->output)},
        {"k_map", name(base + "-k.csv")},
        {"textured_map", name(base + "-textured.csv")},
        {"textured_block", gt.block},
        {"textured_count", textured_count},
        {"k_range",
         {*std::min_element(gt.k.begin(), gt.k.end()),
          *std::max_element(gt.k.begin(), gt.k.end())}},
        {"ground_truth", name(gt_path)},
        {"ground_truth_scale", scale},
    };
    // The five files appear together or not at all (also when interrupted).
    lf::PublishGroup outputs;
    lf::save_image(o->output, r.lf.image, save);
    lf::save_text_atomically(base + "-k.csv", lf::synth::format_map_csv(gt.rows, gt.cols, gt.k));
    lf::save_text_atomically(base + "-textured.csv",
                             lf::synth::format_map_csv(gt.rows, gt.cols, textured));
    lf::save_image(gt_path, lf::quantize(truth, scene.bits), save);
    lf::save_text_atomically(base + ".json", side.dump(2) + "\n");
    // A hexagonal or turned camera cannot be given by --mi alone: its camera
    // file goes beside the image (picked up by every command).
    if (!r.lf.grid.rectilinear() || scene.grid.lens_types == 3)
      lf::save_camera_file(lf::camera_file_for(o->output), lf::camera_of(r.lf));
    if (o->white)
      lf::save_image(base + "-white" + std::filesystem::path(o->output).extension().string(),
                     lf::synth::white_image(scene), save);
    outputs.publish();
    progress.done();
    std::printf(
        "%s: %dx%d, %d channels, %d-bit, %dx%d micro images of %gx%g px, %zu layers, K %d..%d, "
        "%d of %d reference blocks textured; ground truth %dx%d at scale %d\n",
        o->output.c_str(), r.lf.image.width(), r.lf.image.height(), scene.channels, scene.bits,
        scene.rows, scene.cols, scene.grid.pitch_x, scene.grid.pitch_y, scene.layers.size(),
        side["generated"]["k_range"][0].get<int>(), side["generated"]["k_range"][1].get<int>(),
        textured_count, gt.rows * gt.cols, truth.width, truth.height, scale);
  });
}

}  // namespace lfapp
