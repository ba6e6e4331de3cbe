#pragma once
// Everything `lfview vote` checks before the first pair (spec: a problem is
// reported then, with the file and the reason, never mid-session): the session
// file, that every image loads, the votes file (writable, its header, its
// rows), the participant and version, and where to resume.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lfview/image/image_io.hpp"
#include "lfview/study/adaptive_chooser.hpp"
#include "lfview/study/schedule.hpp"
#include "lfview/study/session.hpp"
#include "lfview/study/votes_file.hpp"

namespace lf {

struct VoteRequest {
  std::string session_path;
  std::string participant;     // empty: the first free P001, P002, ...
  std::optional<int> version;  // empty: the participant's, or the next in turn
  std::string votes_path;      // empty: default_votes_path(session_path)
  LoadOptions load;
  std::shared_ptr<FileSystemCalls> file_calls;  // tests inject failures here
  // Check everything (the votes file can be written too), read the votes file
  // if it exists, create and lock nothing; a finished participant is no error.
  bool dry_run = false;
};

struct ImageSize {
  int width = 0, height = 0;
};

struct PreparedVote {
  std::unique_ptr<Session> session;  // stable address: the schedule points into it
  std::unique_ptr<VotesFile> votes;  // null in a dry run
  std::string votes_path;
  std::string participant;
  int version = 1;
  uint64_t seed = 0;  // participant_seed(session seed, participant)
  std::vector<Trial> schedule;
  size_t first = 0;  // trials already recorded: the session resumes at this one
  std::map<std::string, ImageSize> image_sizes;  // image id -> decoded size
  std::unique_ptr<AdaptiveChooser> chooser;      // adaptive design only
};

// SESSION.json -> SESSION-votes.csv beside it.
std::string default_votes_path(const std::string& session_path);

// The first of P001, P002, ... with no row in `rows`.
std::string next_free_participant(const std::vector<VoteRow>& rows);

// Where participant P of `session` resumes: the number of their rows, after
// checking that the rows are the start of their schedule. Throws InputError
// "VOTES:LINE: ..." when a row does not match (the session file changed?).
size_t resume_point(const std::vector<VoteRow>& rows, const std::string& votes_path,
                    const std::string& session_name, const std::string& participant, int version,
                    const std::vector<Trial>& schedule);

// Does every check, in order: session, images, votes file, participant,
// version, resume. Throws InputError; creates the votes file (header only)
// only when everything before it is valid, and never in a dry run.
PreparedVote prepare_vote(const VoteRequest& request);

}  // namespace lf
