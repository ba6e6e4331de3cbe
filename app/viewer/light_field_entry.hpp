#pragma once
// One light field in the viewer's list: where it comes from, whether it is
// loaded (each is loaded when first selected, as in the thesis), and the
// parameters of every tab for it.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "lfview/render/geometry.hpp"
#include "lfview/synth/demo.hpp"
#include "viewer/tabs.hpp"

namespace lfapp {

struct LightFieldSource {
  std::string path;   // a file, or "demo"
  std::string pitch;  // --mi text ("74.5x74.47"); empty for the demo
  double origin_x = 0, origin_y = 0;
  lf::DemoSize demo_size;  // for "demo"
  unsigned long long max_pixels = 1ull << 28;
};

// Loads the file (or builds the demo) and resolves its grid; throws lf::InputError.
lf::LightField load_light_field(const LightFieldSource& source);

struct LightFieldEntry {
  enum class State { Unloaded, Loading, Loaded, Failed };
  LightFieldSource source;
  std::string label;  // shown in the list
  State state = State::Unloaded;
  std::shared_ptr<const lf::LightField> lf;
  std::string error;
  std::array<lf::RenderSettings, kTabCount> settings{};  // valid once loaded
};

// The label for a source: the file name, or "demo 37 px 24x32".
std::string source_label(const LightFieldSource& source);

}  // namespace lfapp
