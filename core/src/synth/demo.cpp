// The embedded demo is the "demo" preset of the synthetic generator.
#include "lfview/synth/demo.hpp"

#include "lfview/synth/synth.hpp"

namespace lf {

LightField make_demo_light_field(const DemoSize& size) {
  return synth::generate(synth::make_preset("demo", {double(size.mi), size.rows, size.cols})).lf;
}

}  // namespace lf
