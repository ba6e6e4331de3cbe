// `lfview batch`: a whole subjective test (stimuli and session) from one plan.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/number_options.hpp"
#include "lfview/study/batch.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct BatchCliOptions {
  std::string plan, out_dir;
  int jobs = 0;
  bool quiet = false;
};

}  // namespace

void register_batch(CLI::App& app) {
  auto o = std::make_shared<BatchCliOptions>();
  CLI::App* cmd = app.add_subcommand("batch",
                                     "Render every image of a test plan once (for presentation) "
                                     "and write the session file for 'lfview vote'.");
  cmd->add_option("PLAN", o->plan, "Plan file (JSON, docs/plan-format.md).")->required();
  cmd->add_option("-o,--output", o->out_dir,
                  "Stimuli folder: images/, manifest.json and session.json are written there. "
                  "Running again keeps finished images and renders only what changed.")
      ->required();
  integer_in(
      cmd->add_option("--jobs", o->jobs, "Images rendered in parallel. Default 0: one per core."),
      0, 256);
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr.");
  cmd->callback([o] {
    lf::require_input_file("PLAN", o->plan);
    lf::require_output_folder("-o", o->out_dir);
    const lf::Plan plan =
        lf::load_plan(o->plan);  // every problem of the plan is reported here, before rendering
    for (const std::string& note : plan.notes)
      std::fprintf(stderr, "lfview: note: %s\n", note.c_str());
    std::printf("plan %s: %zu contents, %zu tests, %zu unique images, %zu versions\n",
                plan.name.c_str(), plan.contents.size(), plan.tests.size(), plan.images.size(),
                plan.versions.size());
    lf::BatchOptions options;
    options.out_dir = o->out_dir;
    options.jobs = o->jobs;
    if (!o->quiet)
      options.progress = [](const lf::BatchProgress& p) {
        std::fprintf(stderr, "lfview batch: [%d/%d] %.1f s elapsed, about %.0f s left: %s\n",
                     p.done, p.total, p.elapsed_s, p.remaining_s, p.last_image.c_str());
      };
    const lf::BatchReport r = lf::run_batch(plan, options);
    if (!r.warning.empty()) std::fprintf(stderr, "lfview batch: warning: %s\n", r.warning.c_str());
    std::printf("%d images: %d rendered, %d unchanged kept, %d stale removed, in %.1f s\n",
                r.images, r.rendered, r.kept, r.removed, r.seconds);
    std::printf("session: %s/session.json (run it with: lfview vote %s/session.json)\n",
                o->out_dir.c_str(), o->out_dir.c_str());
  });
}

}  // namespace lfapp
