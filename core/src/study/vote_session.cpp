#include "lfview/study/vote_session.hpp"

#include <tbb/parallel_for.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>

#include "lfview/util/csv.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/paths.hpp"

namespace lf {

std::string default_votes_path(const std::string& session_path) {
  std::filesystem::path p(session_path);
  if (p.extension() == ".json") p.replace_extension();
  return p.string() + "-votes.csv";
}

std::string next_free_participant(const std::vector<VoteRow>& rows) {
  std::set<std::string> used;
  for (const auto& r : rows) used.insert(r.participant);
  for (int i = 1;; ++i) {
    char id[16];
    std::snprintf(id, sizeof id, "P%03d", i);
    if (!used.count(id)) return id;
  }
}

namespace {

// Decodes every image once (in parallel) and reports the first that fails, in
// file order, with how many more fail.
std::map<std::string, ImageSize> check_images(const Session& s, const LoadOptions& load) {
  std::vector<ImageSize> sizes(s.images.size());
  std::vector<std::string> errors(s.images.size());
  tbb::parallel_for(size_t(0), s.images.size(), [&](size_t i) {
    try {
      const Image im = load_image(s.images[i].resolved_path, load);
      sizes[i] = {im.width(), im.height()};
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
  });
  std::map<std::string, ImageSize> out;
  for (size_t i = 0; i < s.images.size(); ++i) {
    if (!errors[i].empty()) {
      const auto more = std::count_if(errors.begin() + long(i) + 1, errors.end(),
                                      [](auto& e) { return !e.empty(); });
      throw InputError(s.source + ": images[" + std::to_string(i) + "] \"" + s.images[i].id +
                       "\": " + errors[i] +
                       (more ? " (and " + std::to_string(more) + " more images fail)" : ""));
    }
    out[s.images[i].id] = sizes[i];
  }
  return out;
}

std::vector<const VoteRow*> rows_of(const std::vector<VoteRow>& rows, const std::string& session,
                                    const std::string& participant) {
  std::vector<const VoteRow*> out;
  for (const auto& r : rows)
    if (r.session == session && r.participant == participant) out.push_back(&r);
  return out;
}

int choose_version(const PreparedVote& p, const std::vector<VoteRow>& rows,
                   const VoteRequest& req) {
  const Session& s = *p.session;
  const auto mine = rows_of(rows, s.name, p.participant);
  if (!mine.empty()) {
    const int recorded = mine.front()->version;
    if (req.version && *req.version != recorded)
      throw InputError("--version " + std::to_string(*req.version) + ": participant " +
                       p.participant + " already voted in version " + std::to_string(recorded) +
                       " of session " + s.name + " (" + p.votes_path + ":" +
                       std::to_string(mine.front()->line) + ")");
    return recorded;
  }
  if (req.version) return *req.version;
  // A new participant gets the versions in turn.
  std::set<std::string> others;
  for (const auto& r : rows)
    if (r.session == s.name) others.insert(r.participant);
  return s.versions[others.size() % s.versions.size()].number;
}

}  // namespace

size_t resume_point(const std::vector<VoteRow>& rows, const std::string& votes_path,
                    const std::string& session_name, const std::string& participant, int version,
                    const std::vector<Trial>& schedule) {
  const auto mine = rows_of(rows, session_name, participant);
  for (size_t i = 0; i < mine.size(); ++i) {
    const VoteRow& r = *mine[i];
    const std::string where =
        votes_path + ":" + std::to_string(r.line) + ": participant " + participant + ", ";
    if (r.version != version)
      throw InputError(where + "version " + std::to_string(r.version) + " after version " +
                       std::to_string(version));
    if (i >= schedule.size())
      throw InputError(where + "more rows than the " + std::to_string(schedule.size()) +
                       " trials of the schedule");
    const Trial& t = schedule[i];
    if (t.pending) {  // adaptive: any pair of the version, checked when the trial is rebuilt
      if (r.trial != t.label)
        throw InputError(where + "trial " + r.trial + ", but the schedule's " +
                         std::to_string(i + 1) + "th presentation is trial " + t.label +
                         " (was the session file changed?)");
      continue;
    }
    if (r.trial != t.label || r.pair_id != t.pair_id || r.order != order_name(t.order))
      throw InputError(where + "trial " + r.trial + " is pair " + r.pair_id + " " + r.order +
                       ", but the schedule's " + std::to_string(i + 1) +
                       "th presentation is trial " + t.label + ", pair " + t.pair_id + " " +
                       order_name(t.order) + " (was the session file changed?)");
  }
  return mine.size();
}

PreparedVote prepare_vote(const VoteRequest& req) {
  PreparedVote p;
  p.session = std::make_unique<Session>(load_session(req.session_path));
  const Session& s = *p.session;
  p.image_sizes = check_images(s, req.load);
  if (!req.participant.empty() && !is_identifier(req.participant))
    throw InputError("--participant \"" + req.participant +
                     "\": not an identifier (1 to 64 letters, digits, '_', '-' or '.')");
  if (req.version && !s.find_version(*req.version))
    build_schedule(s, *req.version, "");  // throws the message
  p.votes_path = req.votes_path.empty() ? default_votes_path(req.session_path) : req.votes_path;
  const std::string& votes_path = p.votes_path;
  std::vector<VoteRow> dry_rows;
  if (!req.dry_run) {
    p.votes = std::make_unique<VotesFile>(votes_path, req.file_calls);
  } else {
    // What opening it for real would refuse: a directory, a missing folder,
    // no write permission (the file, or the folder it would be made in).
    require_output_file("--votes", votes_path);
    const bool exists = std::filesystem::exists(votes_path);
    const std::string target =
        exists ? votes_path : std::filesystem::path(votes_path).parent_path().string();
    if (::access(target.empty() ? "." : target.c_str(), W_OK) != 0)
      throw InputError("--votes '" + votes_path + "': cannot write: " + std::strerror(errno));
    if (exists) {
      // As the kiosk will read it once it has cut off a torn tail.
      const std::string text = read_text_file(votes_path);
      const size_t keep = complete_length(text);
      if (keep > 0) dry_rows = parse_votes(text.substr(0, keep), votes_path);
    }
  }
  const std::vector<VoteRow>& rows = p.votes ? p.votes->rows() : dry_rows;
  p.participant = req.participant.empty() ? next_free_participant(rows) : req.participant;
  p.version = choose_version(p, rows, req);
  p.seed = participant_seed(s.seed, p.participant);
  p.schedule = build_schedule(s, p.version, p.participant);
  if (p.schedule.empty())
    throw InputError(s.source + ": version " + std::to_string(p.version) + " shows no pair");
  p.first = resume_point(rows, votes_path, s.name, p.participant, p.version, p.schedule);
  if (s.design == Design::Adaptive) {
    // The trials already voted are the pairs recorded; the chooser sees every vote of the session.
    const auto mine = rows_of(rows, s.name, p.participant);
    const auto shown = version_pairs(s, p.version);
    for (size_t i = 0; i < p.first; ++i) {
      if (!p.schedule[i].pending) continue;
      const VoteRow& r = *mine[i];
      auto it = std::find_if(shown.begin(), shown.end(),
                             [&](auto& tp) { return tp.second->id == r.pair_id; });
      if (it == shown.end())
        throw InputError(votes_path + ":" + std::to_string(r.line) + ": pair " + r.pair_id +
                         " is not shown in version " + std::to_string(p.version) +
                         " (was the session file changed?)");
      Trial t = make_trial(s, *it->second, r.order == "XY" ? PairOrder::XY : PairOrder::YX,
                           it->first->id);
      t.number = p.schedule[i].number, t.label = p.schedule[i].label;
      p.schedule[i] = t;
    }
    p.chooser = std::make_unique<AdaptiveChooser>(s, p.version, p.seed, rows);
  }
  if (p.first == p.schedule.size() && !req.dry_run)  // a dry run prints a finished schedule
    throw InputError("participant " + p.participant + " has already voted all " +
                     std::to_string(p.schedule.size()) + " presentations of session " + s.name +
                     " in " + votes_path + "; choose another --participant");
  return p;
}

}  // namespace lf
