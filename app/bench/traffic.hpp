#pragma once
// The bytes an algorithm must read from the lenslet image and write to its
// output: the memory floor of `lfview bench`.
#include <cstddef>

#include "lfview/algorithms.hpp"
#include "lfview/synth.hpp"

namespace lfapp::bench {

struct Traffic {
  size_t read_bytes = 0, write_bytes = 0;
};

// Reads: AV one pixel per MI; SSP P x P per MI; SSPB its W x W window per MI;
// the estimator the union of the rows and columns its block and candidates
// cover (B x w + h x B - B x B per MI); DM/DB the estimator's plus each MI's
// patch (window) at the ground-truth K. Writes: the float output (and a
// 4-byte K per MI for DM/DB). Samples count at their native 1 or 2 bytes.
Traffic traffic(const lf::LightField& lf, const lf::RenderSettings& s, const lf::synth::GroundTruth& truth,
                const lf::ImageF& out);

}  // namespace lfapp::bench
