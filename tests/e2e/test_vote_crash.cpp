// Votes are never lost: a session killed with SIGKILL leaves exactly the votes
// it had saved and resumes at the next one; a write that fails (the file-size
// limit makes the kernel refuse it, as a full disk would) keeps the vote,
// retries it and lets the session go on only once it is saved.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>

#include "lfview/image/image_io.hpp"
#include "lfview/study/schedule.hpp"
#include "lfview/study/session.hpp"
#include "lfview/study/vote_session.hpp"
#include "lfview/study/votes_file.hpp"
#include "lfview/util/error.hpp"
#include "support/run_command.hpp"
#include "support/spawn.hpp"
#include "support/vote_fixture.hpp"

namespace {

std::vector<std::string> vote_args(const lftest::VoteFixture& f, const std::string& script) {
  return {"vote", f.session_path, "--participant", "kim", "--script", script, "--size", "640x360"};
}

// One test of all ten pairs of the five fixture images: 20 presentations.
void ten_pairs(nlohmann::json& j) {
  j.erase("training");
  j.erase("versions");
  nlohmann::json pairs = nlohmann::json::array();
  const char* ids[] = {"img-a", "img-b", "img-c", "img-d", "img-e"};
  for (int i = 0; i < 5; ++i)
    for (int k = i + 1; k < 5; ++k)
      pairs.push_back({{"id", std::string("q") + ids[i] + ids[k]}, {"a", ids[i]}, {"b", ids[k]}});
  j["tests"] = nlohmann::json::array({{{"id", "all"}, {"pairs", pairs}}});
}

size_t resume_point(const lftest::VoteFixture& f) {
  lf::VoteRequest req;
  req.session_path = f.session_path;
  req.participant = "kim";
  req.dry_run = true;
  return lf::prepare_vote(req).first;
}

}  // namespace

TEST_CASE("crash safety: SIGKILL after k votes leaves exactly k rows, resuming asks for vote k+1") {
  const auto f =
      lftest::make_vote_fixture("crash-k", [](nlohmann::json& j) { j.erase("training"); });
  const std::string script = lftest::write_script(
      f, "k.txt", "key Enter\nvote 1\nwait 500\nvote -2\nwait 500\nvote 3\nwait 500\npause\n");
  const lftest::Spawned s = lftest::spawn_lfview(vote_args(f, script));
  REQUIRE(lftest::wait_for_output(s, "paused"));
  const int status = lftest::kill_and_reap(s, SIGKILL);
  CHECK((WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL));
  const std::string text = lftest::read_text(f.votes_path);
  const auto rows = lf::read_votes_file(f.votes_path);
  CHECK(rows.size() == 3);
  CHECK(text.back() == '\n');
  CHECK(resume_point(f) == 3);

  const std::string more = lftest::write_script(
      f, "more.txt", "shot " + f.dir + "/welcome-back.png\nkey Enter\nvote 0\nwait 500\n");
  const auto r = lftest::run_lfview(vote_args(f, more));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("first=4 trials=4") != std::string::npos);
  CHECK(r.out.find("state=trial trial=4") != std::string::npos);
  CHECK(r.out.find("state=trial trial=1") == std::string::npos);
  const auto after = lf::read_votes_file(f.votes_path);
  REQUIRE(after.size() == 4);
  CHECK(after[3].trial == "4");
  CHECK(lftest::read_text(f.votes_path).rfind(text, 0) == 0);  // the old rows untouched
}

TEST_CASE(
    "crash safety: killed at any moment, the file holds only whole rows and resumes after them") {
  const auto f = lftest::make_vote_fixture("crash-any", ten_pairs);
  std::string text = "key Enter\n";
  for (int i = 0; i < 20; ++i) text += "vote " + std::to_string(i % 7 - 3) + "\n";
  const std::string script = lftest::write_script(f, "any.txt", text);
  size_t before = 0;
  for (int k : {2, 6, 11}) {
    // Under load the kill lands later and more rows are saved; a round that
    // cannot reach k more votes of the 20 is skipped, not failed.
    if (before + size_t(k) > 20) break;
    auto args = vote_args(f, script);
    args.insert(args.end(), {"--interstitial-ms", "0"});
    const lftest::Spawned s = lftest::spawn_lfview(args);
    // Kill while it keeps voting, right after it reports k saved votes.
    REQUIRE(lftest::wait_for_output(s, "saved=" + std::to_string(k) + "\n"));
    lftest::kill_and_reap(s, SIGKILL);
    const auto rows = lf::read_votes_file(f.votes_path);  // throws on a torn row
    CHECK(rows.size() >= before + size_t(k));
    CHECK(lftest::read_text(f.votes_path).back() == '\n');
    // Under load the kill may land after the last vote: then the (dry-run)
    // resume point is the end of the schedule, 20.
    CHECK(resume_point(f) == rows.size());
    for (size_t i = 0; i < rows.size(); ++i) CHECK(rows[i].trial == std::to_string(i + 1));
    before = rows.size();
    if (before >= 20) break;
  }
}

TEST_CASE(
    "failing writes: the kernel refuses a row half-way, the vote is kept, retried and saved once") {
  const auto f = lftest::make_vote_fixture("fsize", [](nlohmann::json& j) { j.erase("training"); });
  // Rows as they will be written (the rt and time follow from the script).
  const lf::Session session = lf::load_session(f.session_path);
  const auto schedule = lf::build_schedule(session, 1, "kim");
  auto row = [&](size_t i, int score, int rt, const char* time) {
    const lf::Trial& t = schedule[i];
    return lf::format_vote_row({"kim", "fixture", 1, t.label, t.pair_id, lf::order_name(t.order),
                                t.left->path, t.right->path, score, rt, time});
  };
  const std::string header = std::string(lf::kVotesHeader) + "\n";
  const std::string r1 = row(0, 1, 200, "2000-01-01T00:00:00.200Z");
  const std::string r2 = row(1, -2, 300, "2000-01-01T00:00:01.000Z");
  const std::string r3 = row(2, 3, 100, "2000-01-01T00:00:05.600Z");
  const size_t limit = header.size() + r1.size() + 10;  // the second row stops after 10 bytes
  const std::string fail_shot = f.dir + "/save-failed.png";
  const std::string script = lftest::write_script(
      f, "fsize.txt",
      "key Enter\nwait 200\nvote 1\nwait 500\nfsize-limit " + std::to_string(limit) +
          "\nwait 300\nvote -2\nshot " + fail_shot +
          "\nwait 3000\nkey Enter\nclick retry\nkey 7 Left\n" +
          "fsize-limit none\nwait 1000\nwait 500\nwait 100\nvote 3\nwait 500\n");
  const auto r = lftest::run_lfview(vote_args(f, script));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  // While the limit holds, the trace on stdout (a file here) is refused too;
  // the vote made at t=1000 is saved by the first automatic retry after it.
  CHECK(r.out.find("t=5000 state=interstitial saved=2") != std::string::npos);
  CHECK(r.out.find("state=interstitial saved=3") != std::string::npos);
  CHECK(lftest::read_text(f.votes_path) == header + r1 + r2 + r3);
  // The screen said so: the panel under the images is red.
  const lf::Image shot = lf::load_image(fail_shot);
  const uint8_t* p = shot.data8() + (size_t(shot.height() - 4) * shot.width() + 4) * 3;
  CHECK(int(p[0]) == 170);
  CHECK(int(p[1]) == 40);
}

TEST_CASE("failing writes: an injected disk-full is shown, retried, and the session waits for it") {
  const auto f =
      lftest::make_vote_fixture("fail-writes", [](nlohmann::json& j) { j.erase("training"); });
  const std::string script =
      lftest::write_script(f, "w.txt",
                           "key Enter\nfail-writes always\nwait 100\nvote 2\nwait "
                           "2500\nkey Enter\nfail-writes 1\nwait 1000\n"
                           "click retry\nwait 600\nvote -1\nwait 500\n");
  const auto r = lftest::run_lfview(vote_args(f, script));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("t=100 state=save-failed trial=1") != std::string::npos);
  CHECK(r.out.find("error=\"No space left on device\"") != std::string::npos);
  CHECK(r.out.find("t=100 state=interstitial") == std::string::npos);  // no going on as if saved
  // Automatic retries at 1100, 2100, manual at 2600 (Enter), 3600 (automatic,
  // the last injected failure), then the click at 3600 saves it.
  CHECK(r.out.find("t=3600 state=interstitial saved=1") != std::string::npos);
  const auto rows = lf::read_votes_file(f.votes_path);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].score == 2);
  CHECK(rows[0].rt_ms == 100);
  CHECK(rows[0].time_utc == "2000-01-01T00:00:00.100Z");
  CHECK(rows[1].trial == "2");
}

TEST_CASE("failing writes: leaving with a vote unsaved prints it and exits 1") {
  const auto f =
      lftest::make_vote_fixture("fail-quit", [](nlohmann::json& j) { j.erase("training"); });
  const std::string script = lftest::write_script(
      f, "q.txt", "fail-writes always\nkey Enter\nvote 2\nwait 2000\nkey Ctrl+Shift+Q\n");
  const auto r = lftest::run_lfview(vote_args(f, script));
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("lfview vote: a vote could not be saved (No space left on device); " +
                   f.votes_path + " ends with the last saved vote; here is the unsaved row") !=
        std::string::npos);
  CHECK(r.err.find("\nkim,fixture,1,1,") != std::string::npos);
  CHECK(lftest::read_text(f.votes_path) == std::string(lf::kVotesHeader) + "\n");
}

TEST_CASE(
    "failing writes: a row cut short by a full disk is cut back, quit and kill leave whole rows") {
  const auto f =
      lftest::make_vote_fixture("fsize-quit", [](nlohmann::json& j) { j.erase("training"); });
  const std::string header = std::string(lf::kVotesHeader) + "\n";
  // Room for the header, the first row and 10 bytes of the second.
  const std::string limit = std::to_string(header.size() + 120 + 10);
  const std::string quit =
      lftest::write_script(f, "quit.txt",
                           "key Enter\nvote 1\nwait 500\nfsize-limit " + limit +
                               "\nvote -2\nwait 2000\nkey Ctrl+Shift+Q\n");
  const auto r = lftest::run_lfview_stderr_piped(vote_args(f, quit));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find(f.votes_path + " ends with the last saved vote") != std::string::npos);
  const std::string after_quit = lftest::read_text(f.votes_path);
  CHECK(after_quit.back() == '\n');
  REQUIRE(lf::read_votes_file(f.votes_path).size() == 1);  // throws on a torn row
  CHECK(resume_point(f) == 1);                             // the unsaved vote is asked again

  // Killed on the "save failed" screen: the same, and the next start needs no repair.
  // The limit refuses the trace on stdout too; a screenshot is exempt: the event.
  const std::string shot = f.dir + "/failed.png";
  const std::string kill = lftest::write_script(
      f, "kill.txt",
      "key Enter\nfsize-limit " + limit + "\nvote 2\nwait 2000\nshot " + shot + "\npause\n");
  const lftest::Spawned s = lftest::spawn_lfview(vote_args(f, kill));
  REQUIRE(lftest::wait_until(s, [&] { return std::filesystem::exists(shot); }));
  lftest::kill_and_reap(s, SIGKILL);
  CHECK(lftest::read_text(f.votes_path) == after_quit);
  const auto again = lftest::run_lfview(
      vote_args(f, lftest::write_script(f, "go.txt", "key Enter\nvote 3\nwait 500\n")));
  INFO(again.out << again.err);
  CHECK(again.exit_code == 0);
  CHECK(again.err.find("cut short") == std::string::npos);
  CHECK(lf::read_votes_file(f.votes_path).size() == 2);
}

TEST_CASE("failing writes: a torn tail left by another program is repaired on start, with a note") {
  const auto f =
      lftest::make_vote_fixture("torn-start", [](nlohmann::json& j) { j.erase("training"); });
  const std::string go = lftest::write_script(f, "go.txt", "key Enter\nvote 1\nwait 500\n");
  REQUIRE(lftest::run_lfview(vote_args(f, go)).exit_code == 0);
  const std::string saved = lftest::read_text(f.votes_path);
  lftest::write_text(f.votes_path, saved + "kim,fixture,1,2,p2,XY");  // 6 of 11 columns
  // Checking the schedule reads it as the kiosk will, and changes nothing.
  const auto schedule =
      lftest::run_lfview({"vote", f.session_path, "--participant", "kim", "--print-schedule"});
  INFO(schedule.err);
  CHECK(schedule.exit_code == 0);
  CHECK(schedule.out.find("resumes at 2 of") != std::string::npos);
  CHECK(lftest::read_text(f.votes_path) == saved + "kim,fixture,1,2,p2,XY");

  const auto r = lftest::run_lfview(vote_args(f, go));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("lfview vote: votes file '" + f.votes_path + "': its last row was cut short") !=
        std::string::npos);
  CHECK(r.err.find("21 bytes removed and kept in " + f.votes_path + ".torn-") != std::string::npos);
  CHECK(r.out.find("first=2 ") != std::string::npos);
  const auto rows = lf::read_votes_file(f.votes_path);
  REQUIRE(rows.size() == 2);
  CHECK(rows[1].trial == "2");
  CHECK(lftest::read_text(f.votes_path).rfind(saved, 0) == 0);
}
