#pragma once
// A small paired-comparison session on disk for the voting tests: tiny PNG
// stimuli and a session file with training, two tests, groups and versions.
#include <nlohmann/json.hpp>
#include <string>

namespace lftest {

struct VoteFixture {
  std::string dir, session_path, votes_path;
  nlohmann::json session;  // what was written
};

// Writes images img-a.png .. img-e.png (one content, solid colours) and a
// session: training pair "train-1"; test "t1" (pairs p1 a-b, p2 a-c, groups
// A = {p1}, B = {p2}); test "t2" (pair p3 d-e, group A); versions 1 (t1 A, t2 A)
// and 2 (t1 B, t2 A). `edit` may change the JSON before it is written.
VoteFixture make_vote_fixture(const std::string& name, void (*edit)(nlohmann::json&) = nullptr);

// The fixture's session JSON alone (no files), for tests that only parse it.
nlohmann::json vote_fixture_json();

// Writes a file (a kiosk script) into the fixture's folder; returns its path.
std::string write_script(const VoteFixture& fixture, const std::string& name,
                         const std::string& text);

// Rewrites the session file from fixture.session.
void write_session(const VoteFixture& fixture);

}  // namespace lftest
