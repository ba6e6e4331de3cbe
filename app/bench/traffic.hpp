#pragma once
// The bytes an algorithm must read from the lenslet image and write to its
// output: the memory floor of `lfview bench`.
#include <cstddef>

#include "lfview/render/algorithms.hpp"

namespace lfapp::bench {

struct Traffic {
  size_t read_bytes = 0, write_bytes = 0;
};

// Reads: AV one pixel per MI; SSP P x P per MI; SSPB its W x W window per MI;
// DM each MI's P x P patch and DB its Wn x Wn window at the map it renders
// from (`map`, required for DM/DB). Writes: the float output. Samples count
// at their native 1 or 2 bytes.
Traffic traffic(const lf::LightField& lf, const lf::RenderSettings& s, const lf::DisparityMap* map,
                const lf::ImageF& out);
// The same reads, writing `write_bytes` (an output in another storage).
Traffic traffic(const lf::LightField& lf, const lf::RenderSettings& s, const lf::DisparityMap* map,
                size_t write_bytes);

// The estimator reads the union of the rows and columns its block and the
// candidates cover (B x w + h x B - B x B pixels per MI) and writes one
// 4-byte K per MI.
Traffic estimator_traffic(const lf::LightField& lf, const lf::DisparityParams& params);

}  // namespace lfapp::bench
