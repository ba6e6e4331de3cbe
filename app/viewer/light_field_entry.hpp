#pragma once
// One light field in the viewer's list: where it comes from, whether it is
// loaded (each is loaded when first selected, as in the thesis), its camera
// (one per light field, in lf) and the algorithm parameters of every tab.
#include <array>
#include <memory>
#include <string>

#include "lfview/render/light_field_source.hpp"
#include "viewer/tabs.hpp"

namespace lfapp {

struct LightFieldEntry {
  enum class State { Unloaded, Loading, Loaded, Failed };
  lf::LightFieldSource source;
  std::string label;  // shown in the list
  State state = State::Unloaded;
  std::shared_ptr<const lf::LightField> lf;  // with its camera: grid and flip
  std::string error;
  std::array<lf::RenderSettings, kTabCount> settings{};  // valid once loaded
};

// The label for a source: the file name, or "demo 37 px 24x32".
std::string source_label(const lf::LightFieldSource& source);

}  // namespace lfapp
