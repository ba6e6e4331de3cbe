// `lfview analyze`: the statistics of paired-comparison votes (thesis
// chapter 6 and beyond), written as a report with tables and charts.
#include <cstdio>
#include <limits>
#include <memory>
#include <sstream>

#include "analyze/report.hpp"
#include "analyze/session_map.hpp"
#include "cli/commands.hpp"
#include "cli/number_options.hpp"
#include "cli/progress.hpp"
#include "lfview/analysis/analysis.hpp"
#include "lfview/analysis/votes.hpp"
#include "lfview/study/session.hpp"
#include "lfview/util/atomic_file.hpp"
#include "lfview/util/csv.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lfapp {
namespace {

struct AnalyzeOptions {
  std::vector<std::string> votes;
  std::string session, output;
  bool skip_bad_rows = false, no_charts = false, quiet = false;
  int bootstrap = 1000;
  std::uint64_t seed = 1;
  double min_consistency = 0.5, outlier_dist = 1.5;
  std::string exclude, exclude_file;
};

// --exclude P03,P11 and --exclude-file FILE (one participant a line, then
// optionally why; '#' starts a comment) -> (participant, why).
std::vector<std::pair<std::string, std::string>> excluded_participants(const AnalyzeOptions& o) {
  std::vector<std::pair<std::string, std::string>> out;
  std::stringstream list(o.exclude);
  for (std::string id; std::getline(list, id, ',');)
    if (!id.empty()) out.push_back({id, "given on the command line"});
  if (!o.exclude_file.empty()) {
    std::stringstream text(lf::read_text_file(o.exclude_file));
    int n = 0;
    for (std::string line; std::getline(text, line);) {
      ++n;
      if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
      std::stringstream words(line);
      std::string id, why;
      if (!(words >> id)) continue;
      std::getline(words >> std::ws, why);
      out.push_back({id, why.empty() ? o.exclude_file + ":" + std::to_string(n) : why});
    }
  }
  return out;
}

void run(const AnalyzeOptions& o) {
  namespace la = lf::analysis;
  if (!o.session.empty()) lf::require_input_file("--session", o.session);
  lf::require_output_folder("-o", o.output);
  la::VoteTable votes = la::read_votes(o.votes);
  if (!votes.bad.empty()) {
    const size_t shown = std::min<size_t>(votes.bad.size(), 20);
    for (size_t i = 0; i < shown; ++i)
      std::fprintf(stderr, "%s: %s\n", o.skip_bad_rows ? "skipped" : "bad row",
                   votes.bad[i].message().c_str());
    if (votes.bad.size() > shown)
      std::fprintf(stderr, "... and %zu more\n", votes.bad.size() - shown);
    if (!o.skip_bad_rows)
      throw lf::InputError(std::to_string(votes.bad.size()) +
                           " malformed row(s) in the votes (first: " + votes.bad.front().message() +
                           "); fix them or give --skip-bad-rows to skip them");
    std::fprintf(stderr, "lfview analyze: skipped %zu malformed row(s)\n", votes.bad.size());
  }
  la::SessionMap session;
  const auto excluded = excluded_participants(o);
  for (const auto& [id, why] : excluded) {
    const size_t before = votes.votes.size();
    const std::string& who = id;  // clang 14 cannot capture a structured binding
    std::erase_if(votes.votes, [&](const la::VoteRecord& v) { return v.participant == who; });
    if (votes.votes.size() == before)
      throw lf::InputError("--exclude " + id + ": no participant of that name in the votes files");
  }
  std::string presentation_note;
  if (!o.session.empty()) {
    session = read_session_map(o.session);
    const lf::Presentation pr = lf::load_session(o.session).presentation;
    if (pr.default_score)
      presentation_note =
          "the scale started at " + std::to_string(*pr.default_score) +
          " for every pair (presentation.default_score), so a vote may not be a choice";
    if (pr.min_view_ms > 0)
      presentation_note += std::string(presentation_note.empty() ? "" : "; ") +
                           "votes were possible after " + std::to_string(pr.min_view_ms) +
                           " ms (presentation.min_view_ms)";
  }
  const la::Dataset data = la::build_dataset(votes.votes, o.session.empty() ? nullptr : &session);
  la::AnalysisOptions ao;
  ao.bootstrap = o.bootstrap;
  ao.seed = o.seed;
  ao.min_consistency = o.min_consistency;
  ao.outlier_dist = o.outlier_dist;
  ao.screening.min_agreement = o.min_consistency;
  ao.screening.max_dist_l = o.outlier_dist;
  Progress progress("analyze", o.quiet);
  progress.stage("scaling " + std::to_string(votes.votes.size()) + " votes with " +
                 std::to_string(o.bootstrap) + " bootstrap resamples");
  ao.progress = progress.share();
  const la::Analysis analysis = la::analyze(data, ao);
  progress.stage(std::string("writing the report") +
                 (o.no_charts ? " and tables" : ", tables and charts") + " to " + o.output);
  report::ReportInput in;
  in.files = o.votes;
  in.session_file = o.session;
  in.rows_read = static_cast<int>(votes.votes.size());
  in.skipped = votes.bad;
  in.data = &data;
  in.analysis = &analysis;
  in.charts = !o.no_charts;
  in.excluded = excluded;
  in.presentation_note = presentation_note;
  lf::PublishGroup outputs;  // the report, its tables and charts appear together
  const report::ReportFiles files = report::write_report(in, o.output);
  outputs.publish();
  progress.done();
  std::printf("wrote %s/report.md, %zu tables (CSV) and %zu charts (PNG)\n", o.output.c_str(),
              files.tables.size(), files.charts.size());
}

}  // namespace

void register_analyze(CLI::App& app) {
  auto o = std::make_shared<AnalyzeOptions>();
  CLI::App* cmd = app.add_subcommand("analyze",
                                     "Analyse paired-comparison votes: the thesis's tables "
                                     "(chapter 6), Scheffe's ANOVA, JOD scales with bootstrap "
                                     "CIs and observer screening, written as REPORT_DIR/report.md "
                                     "with CSV tables and PNG charts.");
  cmd->add_option("VOTES", o->votes,
                  "Votes CSV files (the voting mode's format), analysed together.")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--session", o->session,
                  "Session file (JSON) that names each image's content, algorithm and parameters "
                  "and the tests; "
                  "without it image paths name the conditions and each 'session' value of the "
                  "votes is a test.")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output,
                  "Report folder (created when missing; files in it are replaced).")
      ->required();
  cmd->add_flag("--skip-bad-rows", o->skip_bad_rows,
                "Skip malformed rows (listed on stderr and in the report) instead of refusing; "
                "default: refuse.");
  integer_in(cmd->add_option("--bootstrap", o->bootstrap,
                             "Bootstrap resamples of participants for the 95 % JOD confidence "
                             "intervals, at least 500; "
                             "default 1000."),
             500, 1000000);
  integer_in(
      cmd->add_option("--seed", o->seed,
                      "Seed of the bootstrap (the report is reproducible from it); default 1."),
      0, std::numeric_limits<long long>::max());
  number_in(cmd->add_option("--min-consistency", o->min_consistency,
                            "Screening: a participant's XY/YX agreement (share of pairs whose two "
                            "orders' votes differ by at most one step) below this counts against "
                            "them, 0..1; default 0.5."),
            {0, 1});
  number_in(
      cmd->add_option(
          "--outlier-dist", o->outlier_dist,
          "Screening: a pwcmp outlier distance dist_L above this counts against a participant; "
          "default 1.5."),
      kPositive);
  cmd->add_option(
      "--exclude", o->exclude,
      "Participants to leave out, comma-separated (P03,P11); the report says who and why.");
  cmd->add_option(
         "--exclude-file", o->exclude_file,
         "File of participants to leave out: one a line, then optionally why ('#' comments).")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--no-charts", o->no_charts,
                "Write no PNG charts (they need gnuplot); default: write them.");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress lines on stderr.");
  cmd->callback([o] { run(*o); });
}

}  // namespace lfapp
