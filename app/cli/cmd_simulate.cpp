// `lfview simulate`: simulated observers (core/analysis/simulate.hpp) for
// trying the analysis and comparing designs (docs/adaptive.md).
//   lfview simulate votes -o FILE   a votes CSV of careful and careless voters
//   lfview simulate designs         JOD RMSE of the adaptive, random and full designs
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "bench/designs.hpp"
#include "cli/commands.hpp"
#include "cli/progress.hpp"
#include "lfview/analysis/simulate.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/study/votes_file.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lfapp {
namespace {

namespace la = lf::analysis;

std::string truth_text(const std::vector<double>& truth) {
  std::string text;
  for (double v : truth) text += (text.empty() ? "" : ",") + lf::fmt_num(v);
  return text;
}

struct SimulateOptions {
  std::string truth = truth_text(la::kDesignTruth);
  std::string output;
  int careful = 18, random = 1, constant = 1;
  std::vector<int> trials = {112};
  int seeds = 8;
  std::uint64_t seed = 1;
  bool quiet = false;
};

std::vector<double> parse_truth(const std::string& text) {
  std::vector<double> v;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != item.size() || !std::isfinite(x))
      throw lf::InputError("--truth " + text + ": '" + item +
                           "' is not a number (give JOD values, e.g. 0,0.5,1.5)");
    v.push_back(x);
  }
  if (v.size() < 2 || v.size() > 40)
    throw lf::InputError("--truth " + text + ": give 2 to 40 JOD values");
  return v;
}

void write_votes(const SimulateOptions& o) {
  if (o.careful < 0 || o.random < 0 || o.constant < 0 || o.careful + o.random + o.constant < 1 ||
      o.careful + o.random + o.constant > 999)
    throw lf::InputError("--careful, --random, --constant: 0 or more each, 1..999 voters in all");
  la::SimulatedPanel panel;
  panel.truth = parse_truth(o.truth);
  panel.careful = o.careful, panel.random = o.random, panel.constant = o.constant,
  panel.seed = o.seed;
  std::vector<la::VoterKind> kinds;
  const auto votes = la::simulate_votes(panel, &kinds);
  std::string text = std::string(lf::kVotesHeader) + "\n";
  int64_t t = 946684800000;  // 2000-01-01T00:00:00Z
  for (const la::VoteRecord& v : votes) {
    lf::VoteRow r;
    r.participant = v.participant, r.session = v.session, r.version = 1, r.trial = v.trial;
    r.pair_id = v.pair_id, r.order = v.order == la::Order::XY ? "XY" : "YX";
    r.left = v.left, r.right = v.right, r.score = v.score, r.rt_ms = v.rt_ms;
    r.time_utc = lf::format_utc(t += v.rt_ms + 500);
    text += lf::format_vote_row(r);
  }
  lf::save_text_atomically(o.output, text);
  std::printf("wrote %zu votes of %zu simulated participants to %s\n", votes.size(), kinds.size(),
              o.output.c_str());
  for (size_t k = 0; k < kinds.size(); ++k)
    if (kinds[k] != la::VoterKind::Careful)
      std::printf("S%02zu is a careless voter (%s)\n", k + 1,
                  la::voter_kind_name(kinds[k]).c_str());
}

void print_design_comparison(const SimulateOptions& o) {
  const std::vector<double> truth = parse_truth(o.truth);
  if (o.trials.empty()) throw lf::InputError("--trials: give one number of trials or more");
  for (int t : o.trials)
    if (t < 1 || t > 100000) throw lf::InputError("--trials must be in 1..100000");
  if (o.seeds < 1 || o.seeds > 1000) throw lf::InputError("--seeds must be in 1..1000");
  Progress progress("simulate", o.quiet);
  progress.stage("3 designs x " + std::to_string(o.seeds) + " seeds at " +
                 std::to_string(o.trials.size()) + " number(s) of trials");
  const bench::DesignRows rows =
      bench::run_designs(truth, o.trials, o.seeds, o.seed, progress.share());
  progress.done();  // before the table, so that the two do not interleave on a terminal
  std::fputs(bench::designs_markdown(rows).c_str(), stdout);
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "Simulated observers: careful Thurstone voters of a known JOD scale and careless ones "
      "(random or "
      "constant votes), for trying the analysis and comparing designs (docs/adaptive.md).");
  cmd->require_subcommand(1);
  CLI::App* votes =
      cmd->add_subcommand("votes",
                          "Write a votes CSV of a simulated panel judging every pair in both "
                          "orders (careless voters are named on the terminal).");
  votes->add_option("-o,--output", o->output, "Votes file to write (CSV of the voting mode).")
      ->required();
  votes->add_option("--careful", o->careful, "Careful voters; default 18.");
  votes->add_option("--random", o->random, "Careless voters who vote at random; default 1.");
  votes->add_option("--constant", o->constant, "Careless voters who always vote +3; default 1.");
  CLI::App* designs = cmd->add_subcommand("designs",
                                          "Compare the adaptive, random and full designs: JOD RMSE "
                                          "against the truth for the same number "
                                          "of trials, over several seeds (a markdown table).");
  designs
      ->add_option("--trials", o->trials,
                   "Trials per design and seed, comma-separated for several rows; default 112 "
                   "(two rounds of 8 conditions).")
      ->delimiter(',');
  designs->add_option("--seeds", o->seeds, "Seeds averaged; default 8.");
  designs->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr.");
  for (CLI::App* sub : {votes, designs}) {
    sub->add_option("--truth", o->truth,
                    "True JOD of each condition, comma-separated; default " + o->truth + ".");
    sub->add_option("--seed", o->seed, "First seed; default 1.");
  }
  votes->callback([o] { write_votes(*o); });
  designs->callback([o] { print_design_comparison(*o); });
}

}  // namespace lfapp
