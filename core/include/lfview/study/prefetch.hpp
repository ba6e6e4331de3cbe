#pragma once
// Decoding ahead: the next pair's images are read, converted and resized on a
// background thread while the participant looks at the current pair, so
// nothing waits on the disk after the interstitial (spec voting.md).
#include <functional>
#include <future>
#include <map>
#include <mutex>

#include "lfview/image/image.hpp"
#include "lfview/study/display_image.hpp"
#include "lfview/study/schedule.hpp"

namespace lf {

// A pair ready for the screen: RGBA8 images at their display size.
struct DecodedPair {
  PairLayout layout;
  Image left, right;
};

// Where pairs go on the screen (see layout_pair).
struct ScreenGeometry {
  int width = 1920, height = 1080;
  int max_image_height = 720;
  int panel_height = 220;  // the scale and the Vote button under the images
  int margin = 16;
  int gap = 0;  // between the two images (presentation.gap_px, scaled)
};

// Loads both images of `trial` and resizes them for `screen`. Throws InputError.
DecodedPair decode_pair(const Trial& trial, const ScreenGeometry& screen);

class PairPrefetcher {
 public:
  using Decode = std::function<DecodedPair(size_t trial_index)>;
  explicit PairPrefetcher(Decode decode) : decode_(std::move(decode)) {}
  ~PairPrefetcher();  // waits for decodes in flight
  PairPrefetcher(const PairPrefetcher&) = delete;
  PairPrefetcher& operator=(const PairPrefetcher&) = delete;

  // Starts decoding trial `index` in the background (once).
  void request(size_t index);
  bool requested(size_t index) const;
  // Whether its decode has finished (take() will not wait).
  bool ready(size_t index) const;
  // The decoded pair: waits for it, or decodes it now if it was never
  // requested; rethrows the decode's exception. Forgets it afterwards.
  DecodedPair take(size_t index);

 private:
  Decode decode_;
  mutable std::mutex mutex_;
  std::map<size_t, std::shared_future<DecodedPair>> jobs_;
};

}  // namespace lf
