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
  std::string mi, grid;
  std::vector<double> offset;
  std::vector<std::string> dead;
  long long seed = -1;
  double noise = -1, vignetting = -1;
  bool flip = false, list = false, quiet = false;
  int bits = 0, channels = 0, scale = 0;
  int png_level = lf::kDefaultPngLevel;
  std::string output;
};

void parse_grid(const std::string& text, int& rows, int& cols) {
  const size_t x = text.find_first_of("xX");
  char* end = nullptr;
  if (x != std::string::npos) {
    const long r = std::strtol(text.c_str(), &end, 10);
    if (end == text.c_str() + x) {
      const long c = std::strtol(text.c_str() + x + 1, &end, 10);
      if (*end == '\0' && r >= 1 && c >= 1 && r <= 100000 && c <= 100000) {
        rows = int(r), cols = int(c);
        return;
      }
    }
  }
  throw lf::InputError("--grid '" + text + "': expected ROWSxCOLS, integers >= 1 (e.g. 72x96)");
}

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
  double px = 0, py = 0;
  if (!o.mi.empty()) lf::parse_pitch(o.mi, px, py);
  int rows = 0, cols = 0;
  if (!o.grid.empty()) parse_grid(o.grid, rows, cols);
  if (preset) {
    lf::synth::PresetSize size;
    if (px > 0) size.mi = px;
    if (rows > 0) size.rows = rows, size.cols = cols;
    s = lf::synth::make_preset(o.scene, size);
    if (py > 0) s.grid.pitch_y = py;
  } else {
    if (!std::filesystem::exists(o.scene))
      throw lf::InputError("SCENE '" + o.scene +
                           "': neither a preset (plane, two-planes, portrait, slanted, demo) "
                           "nor an existing scene file");
    lf::require_input_file("SCENE", o.scene);
    s = lf::synth::load_scene(o.scene);
    if (px > 0) s.grid.pitch_x = px, s.grid.pitch_y = py;
    if (rows > 0) s.rows = rows, s.cols = cols;
  }
  if (o.offset.size() == 2) s.grid.origin_x = o.offset[0], s.grid.origin_y = o.offset[1];
  if (o.seed >= 0) s.seed = uint64_t(o.seed);
  if (o.noise >= 0) s.noise = o.noise;
  if (o.vignetting >= 0) s.vignetting = o.vignetting;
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
  cmd->add_option("--mi", o->mi,
                  "Micro-image pitch in pixels, P or PxQ. Presets scale their patch sizes with it. "
                  "Default: 37 for "
                  "presets, the file's for scene files.");
  cmd->add_option("--grid", o->grid,
                  "Micro-image grid ROWSxCOLS (72x96 is the thesis's). Default 24x32 for presets.");
  cmd->add_option("--offset", o->offset,
                  "Grid origin X,Y in pixels (top-left of MI (0,0)). Default 0,0.")
      ->delimiter(',')
      ->expected(2);
  integer_in(
      cmd->add_option("--seed", o->seed,
                      "Seed of the noise; it also offsets every texture seed (1 keeps them as "
                      "written). Default 1."),
      0, std::numeric_limits<long long>::max());
  number_in(cmd->add_option("--noise", o->noise,
                            "Gaussian sensor noise, standard deviation in 8-bit steps. Default 0."),
            {0, 1e4});
  number_in(
      cmd->add_option("--vignetting", o->vignetting,
                      "Vignetting strength 0..1: cos^4 falloff to black at min(w, h)/2 from the MI "
                      "centre. Default 0."),
      {0, 1});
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
      "in the lenslet image's format) and NAME.json (sidecar).");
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
