#pragma once
// Scene files: synthetic scenes as JSON (docs/scene-format.md). Parsing is
// strict: an unknown key, a wrong type or a value out of range is one
// InputError naming the file and the field.
#include <nlohmann/json.hpp>
#include <string>

#include "lfview/synth/synth.hpp"

namespace lf::synth {

// `source` names the file in error messages. A "preset" key starts from that
// preset (sized by "mi" and "grid"); other keys then override it. A
// "generated" key (what `lfview synth` adds to its sidecar) is ignored, so a
// sidecar reads back as the scene that made it.
Scene scene_from_json(const nlohmann::json& doc, const std::string& source);
Scene parse_scene(const std::string& text, const std::string& source);
Scene load_scene(const std::string& path);

// Every field written out, layers included: scene_from_json gives it back.
nlohmann::json scene_to_json(const Scene& scene);

}  // namespace lf::synth
