#pragma once
// Renders every image of a plan once, for presentation, and writes the
// manifest and the session file (docs/plan-format.md). Stopping and running
// again keeps finished images; a changed parameter re-renders only the images
// it changes.
#include <functional>
#include <string>

#include "lfview/study/plan.hpp"

namespace lf {

struct BatchProgress {
  int done = 0, total = 0;  // images of this run (rendered or failed so far / to render)
  double elapsed_s = 0, remaining_s = 0;
  std::string last_image;
};

struct BatchOptions {
  std::string out_dir;
  int jobs = 0;  // parallel renderings; 0 = one per core
  std::function<void(const BatchProgress&)> progress;
};

struct BatchReport {
  int images = 0;    // in the plan
  int rendered = 0;  // this run
  int kept = 0;      // finished earlier, unchanged
  int removed = 0;   // stale images of an earlier plan
  double seconds = 0;
  std::string warning;  // an earlier manifest that was ignored, and why
};

BatchReport run_batch(const Plan& plan, const BatchOptions& options);

// The session file (docs/session-format.md) for a plan whose images lie in
// `images/` beside it.
nlohmann::json session_json(const Plan& plan);

}  // namespace lf
