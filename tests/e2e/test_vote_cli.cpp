// `lfview vote` end to end: scripted headless sessions through the real
// binary, exact votes files, the interstitial, screenshots of the pair,
// checks before the first pair, and the schedule printout.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "lfview/image/image_compare.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/study/schedule.hpp"
#include "lfview/study/session.hpp"
#include "lfview/study/votes_file.hpp"
#include "support/run_command.hpp"
#include "support/spawn.hpp"
#include "support/vote_fixture.hpp"

namespace {

std::string write_script(const lftest::VoteFixture& f, const std::string& name,
                         const std::string& text) {
  const std::string path = f.dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

lftest::CommandResult vote(const lftest::VoteFixture& f, const std::string& script,
                           std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"vote", f.session_path, "--script", script, "--size", "800x450"};
  args.insert(args.end(), extra.begin(), extra.end());
  return lftest::run_lfview(args);
}

void no_training(nlohmann::json& j) {
  j.erase("training");
}

bool uniform(const lf::Image& im, int r, int g, int b, int x0, int y0, int x1, int y1) {
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = im.data8() + (size_t(y) * im.width() + x) * im.channels();
      if (p[0] != r || p[1] != g || p[2] != b) return false;
    }
  return true;
}

}  // namespace

TEST_CASE(
    "vote cli: a scripted session writes exactly the expected rows (both orders, the seed's "
    "shuffle, training)") {
  const auto f = lftest::make_vote_fixture(
      "cli-exact", [](nlohmann::json& j) { j["presentation"]["order"] = "shuffle-all"; });
  const std::string script =
      write_script(f, "s.txt",
                   "key Enter\nwait 700\nvote 1\nwait 500\n"
                   "click continue\nwait 1234\nclick score:-2\nclick vote\nwait 800\n"
                   "key Right Right Right Right\nkey Enter\nwait 600\n"
                   "vote -3\nwait 500\nkey 2 Left Right\nkey KPEnter\nwait 500\n");
  const auto r = vote(f, script, {"--participant", "ann", "--version", "1"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  // Every pair appeared with its images already uploaded (decoded ahead).
  CHECK(r.out.find("preloaded=no") == std::string::npos);
  CHECK(r.out.find("t=4834 state=end") != std::string::npos);
  // The order of presentation of participant ann under seed 42, pinned: a
  // change to the shuffle must be deliberate (docs/session-format.md).
  const std::string expected =
      std::string(lf::kVotesHeader) + "\n" +
      "ann,fixture,1,T1,train-1,XY,img-d.png,img-a.png,1,700,2000-01-01T00:00:00.700Z\n"
      "ann,fixture,1,1,p3,YX,img-e.png,img-d.png,-2,1234,2000-01-01T00:00:02.434Z\n"
      "ann,fixture,1,2,p3,XY,img-d.png,img-e.png,3,300,2000-01-01T00:00:03.234Z\n"
      "ann,fixture,1,3,p1,YX,img-b.png,img-a.png,-3,100,2000-01-01T00:00:03.834Z\n"
      "ann,fixture,1,4,p1,XY,img-a.png,img-b.png,-2,0,2000-01-01T00:00:04.334Z\n";
  CHECK(lftest::read_text(f.votes_path) == expected);
  // The same order comes out of the documented algorithm.
  const lf::Session s = lf::load_session(f.session_path);
  const auto schedule = lf::build_schedule(s, 1, "ann");
  const auto rows = lf::read_votes_file(f.votes_path);
  REQUIRE(rows.size() == schedule.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].trial == schedule[i].label);
    CHECK(rows[i].pair_id == schedule[i].pair_id);
    CHECK(rows[i].order == lf::order_name(schedule[i].order));
  }
}

TEST_CASE(
    "vote cli: the interstitial is uniformly mid-gray for exactly its time and ignores input") {
  for (int ms : {500, 250}) {
    const auto f = lftest::make_vote_fixture("cli-gray-" + std::to_string(ms), no_training);
    const std::string shot0 = f.dir + "/gray-0.png", shot1 = f.dir + "/gray-last.png",
                      pair = f.dir + "/pair.png";
    const std::string script = write_script(
        f, "s.txt",
        "key Enter\nwait 100\nvote 2\nshot " + shot0 + "\nwait " + std::to_string(ms - 1) +
            "\nshot " + shot1 +
            "\nkey 7 Enter\nclick score:3\nclick vote\nkey Left\nwait 1\nshot " + pair + "\n");
    const auto r =
        vote(f, script, {"--participant", "P9", "--interstitial-ms", std::to_string(ms)});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("t=100 state=interstitial saved=1") != std::string::npos);
    CHECK(r.out.find("t=" + std::to_string(100 + ms) + " state=trial trial=2") !=
          std::string::npos);
    // Nothing during the gray screen changed the scale.
    const size_t gray = r.out.find("state=interstitial"), next = r.out.find("state=trial trial=2");
    REQUIRE(gray < next);
    CHECK(r.out.substr(gray, next - gray).find("select") == std::string::npos);
    for (const std::string& path : {shot0, shot1}) {
      const lf::Image im = lf::load_image(path);
      REQUIRE(im.width() == 800);
      CHECK(uniform(im, 128, 128, 128, 0, 0, 800, 450));  // every pixel
    }
    CHECK(lf::read_votes_file(f.votes_path).size() ==
          1);  // the ignored Enter and click voted nothing
    // The next pair: both images at a common height, each centred in its half, on mid-gray, with
    // the session's gap (default 16 px at 1080 lines: 7 px here) between them.
    const lf::Image p = lf::load_image(pair);
    const bool yx = r.out.find("trial=2 pair=p1 order=YX") != std::string::npos;
    const int red[3] = {200, 40, 40}, green[3] = {40, 200, 40};
    const int* left = yx ? green : red;
    const int* right = yx ? red : green;
    // 800x450: panel 91 px, margins 6 px, halves of 396 px; the 4:3 images are 396x297 at y = 31,
    // the right one at x = 404.
    CHECK(uniform(p, left[0], left[1], left[2], 2, 33, 394, 326));
    CHECK(uniform(p, right[0], right[1], right[2], 406, 33, 798, 326));
    CHECK(uniform(p, 128, 128, 128, 397, 33, 403, 326));  // the gap
    CHECK(uniform(p, 128, 128, 128, 0, 0, 800, 30));      // above the images
    CHECK(uniform(p, 128, 128, 128, 0, 329, 800, 358));   // between the images and the scale
  }
}

TEST_CASE("vote cli: the quit chord leaves and keeps the votes, a stray Esc does nothing") {
  const auto f = lftest::make_vote_fixture("cli-quit", no_training);
  const std::string script =
      write_script(f, "s.txt",
                   "key Escape\nkey Enter\nkey Escape\nvote 1\nwait 500\nkey Ctrl+Q Escape\n"
                   "vote 2\nwait 500\nkey Ctrl+Shift+Q\nvote 3\nwait 500\n");
  const auto r = vote(f, script);
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("2 votes saved in this run") != std::string::npos);
  CHECK(lf::read_votes_file(f.votes_path).size() == 2);
}

TEST_CASE("vote cli: problems are reported before the first pair, with the file and the reason") {
  SUBCASE("a session file that is not JSON") {
    const auto f = lftest::make_vote_fixture("cli-bad-json");
    std::ofstream(f.session_path) << "{ \"lfview_session\": 1,\n  \"name\": \"x\" \"seed\": 1 }\n";
    const auto r = lftest::run_lfview({"vote", f.session_path, "--script", "/dev/null"});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("lfview vote: " + f.session_path + ": not valid JSON: line 2, column 20") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(f.votes_path));
  }
  SUBCASE("a missing image") {
    const auto f = lftest::make_vote_fixture("cli-no-image");
    std::filesystem::remove(f.dir + "/img-b.png");
    const auto r = lftest::run_lfview({"vote", f.session_path, "--script", "/dev/null"});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(f.session_path + ": images[1] \"img-b\": cannot open '" + f.dir +
                     "/img-b.png': No such file") != std::string::npos);
    CHECK(r.out.find("state=") == std::string::npos);  // no screen was shown
    CHECK_FALSE(std::filesystem::exists(f.votes_path));
  }
  SUBCASE("a votes file of something else, a bad script") {
    const auto f = lftest::make_vote_fixture("cli-bad-votes");
    std::ofstream(f.votes_path) << "name,score\nx,1\n";
    auto r = lftest::run_lfview({"vote", f.session_path, "--script", "/dev/null"});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find(f.votes_path + ":1: the header is 'name,score'") != std::string::npos);
    CHECK(lftest::read_text(f.votes_path) == "name,score\nx,1\n");
    std::filesystem::remove(f.votes_path);
    const std::string script = write_script(f, "bad.txt", "key Enter\nvote 9\n");
    r = lftest::run_lfview({"vote", f.session_path, "--script", script});
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("bad.txt:2: 'vote 9': the score must be an integer in -3..3") !=
          std::string::npos);
    CHECK_FALSE(std::filesystem::exists(f.votes_path));
  }
}

TEST_CASE("vote cli: --print-schedule shows the order and creates nothing") {
  const auto f = lftest::make_vote_fixture("cli-schedule");
  const auto r = lftest::run_lfview(
      {"vote", f.session_path, "--participant", "ann", "--version", "2", "--print-schedule"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("# session fixture, participant ann, version 2, shuffle seed 0x") !=
        std::string::npos);
  CHECK(r.out.find("resumes at 1 of 5") != std::string::npos);
  CHECK(r.out.find(
            "trial,test,pair_id,order,left,right\nT1,training,train-1,XY,img-d.png,img-a.png\n") !=
        std::string::npos);
  CHECK(r.out.find(",t1,p2,XY,img-a.png,img-c.png\n") != std::string::npos);
  CHECK(r.out.find(",t1,p2,YX,img-c.png,img-a.png\n") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(f.votes_path));
}

TEST_CASE("vote cli: Enter and Vote record nothing before a level is chosen") {
  const auto f = lftest::make_vote_fixture("cli-no-default", no_training);
  const std::string script = write_script(
      f, "s.txt", "key Enter\nwait 1300\nkey Enter\nclick vote\nwait 500\nkey Ctrl+Shift+Q\n");
  const auto r = vote(f, script, {"--participant", "P1"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("choice=none") != std::string::npos);
  CHECK(r.out.find("state=interstitial") == std::string::npos);
  CHECK(lf::read_votes_file(f.votes_path).empty());
}

TEST_CASE("vote cli: a session's minimum viewing time and default score") {
  const auto f = lftest::make_vote_fixture("cli-min-view", [](nlohmann::json& j) {
    j.erase("training");
    j["presentation"]["min_view_ms"] = 1000;
    j["presentation"]["default_score"] = 0;
  });
  // Enter at 999 ms is too early; at 1000 ms the pre-selected 0 is recorded.
  const std::string script =
      write_script(f, "s.txt", "key Enter\nwait 999\nkey Enter\nwait 1\nkey Enter\nwait 500\n");
  const auto r = vote(f, script, {"--participant", "P1"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("t=1000 select score=0 vote=enabled") != std::string::npos);
  const auto rows = lf::read_votes_file(f.votes_path);
  REQUIRE(rows.size() == 1);
  CHECK(rows[0].score == 0);
  CHECK(rows[0].rt_ms == 1000);
}

TEST_CASE("vote cli: resuming uses the counter's numbering (practice pairs not counted)") {
  const auto f = lftest::make_vote_fixture("cli-resume-numbering");
  const std::string first =
      write_script(f, "a.txt",
                   "key Enter\nvote 1\nwait 500\nkey Enter\nvote 2\nwait 500\n"
                   "vote 3\nwait 500\nkey Ctrl+Shift+Q\n");
  REQUIRE(vote(f, first, {"--participant", "P1"}).exit_code == 0);
  REQUIRE(lf::read_votes_file(f.votes_path).size() == 3);  // T1, 1, 2
  const std::string again = write_script(f, "b.txt", "key Enter\nvote 0\nwait 500\n");
  const auto r = vote(f, again, {"--participant", "P1"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("resume=\"3 / 4\"") != std::string::npos);
  CHECK(r.out.find("trial=3 pair=") != std::string::npos);
  CHECK(r.out.find("progress=\"3 / 4\"") != std::string::npos);
}

TEST_CASE(
    "vote cli: an adaptive session votes its budget, resumes, and keeps the votes file's format") {
  const auto f = lftest::make_vote_fixture("cli-adaptive", [](nlohmann::json& j) {
    j["design"] = "adaptive";
    j["budget"] = 5;
  });
  const std::string first =
      write_script(f, "a.txt",
                   "key Enter\nvote 1\nwait 500\nkey Enter\nvote 2\nwait 500\n"
                   "vote -1\nwait 500\nkey Ctrl+Shift+Q\n");
  const auto r1 = vote(f, first, {"--participant", "P1"});
  INFO(r1.out << r1.err);
  REQUIRE(r1.exit_code == 0);
  CHECK(r1.out.find("preloaded=no") ==
        std::string::npos);  // chosen and decoded during the interstitial
  const std::string rest = write_script(
      f, "b.txt", "key Enter\nvote 0\nwait 500\nvote 3\nwait 500\nvote -2\nwait 500\n");
  const auto r2 = vote(f, rest, {"--participant", "P1"});
  INFO(r2.out << r2.err);
  REQUIRE(r2.exit_code == 0);
  CHECK(r2.out.find("resume=\"3 / 5\"") != std::string::npos);
  CHECK(r2.out.find("state=end") != std::string::npos);
  const auto rows = lf::read_votes_file(f.votes_path);
  REQUIRE(rows.size() == 6);  // T1 and five test trials
  for (size_t i = 1; i < rows.size(); ++i) {
    CHECK(rows[i].trial == std::to_string(i));
    CHECK((rows[i].pair_id == "p1" || rows[i].pair_id == "p3"));  // version 1's pairs
  }
  const auto schedule =
      lftest::run_lfview({"vote", f.session_path, "--participant", "P2", "--print-schedule"});
  CHECK(schedule.out.find("1,adaptive") != std::string::npos);
}

TEST_CASE(
    "vote cli: the participant's screens never show the votes file or other operator "
    "information") {
  // Every screen of a session (start, practice pair, interstitial, training done, test pair, a
  // failed save, the end), taken by script; a second run differs only in the votes file's path,
  // a third only in the session's name. Shown anywhere, the path would change pixels; the name
  // may only change the start screen's operator line at its foot.
  // Each screen's shot, then the input that leads to the next screen.
  const std::pair<std::string, const char*> screens[] = {
      {"start", "key Enter\nwait 100\n"},
      {"practice", "vote 1\n"},
      {"gray", "wait 500\n"},
      {"training-done", "click continue\nwait 100\nkey 5\n"},
      {"pair", "fail-writes always\nkey Enter\nwait 10\n"},
      {"failed", "fail-writes 0\nwait 1000\nwait 500\n"},
      {"retried", "vote 0\nwait 500\nvote -1\nwait 500\nvote 3\nwait 500\n"},
      {"end", ""}};
  auto run = [&](const std::string& name, const std::string& session_name,
                 const std::string& votes) {
    void (*rename)(nlohmann::json&) = nullptr;
    if (session_name != "fixture") rename = [](nlohmann::json& j) { j["name"] = "another-study"; };
    const auto f = lftest::make_vote_fixture(name, rename);
    std::string script;
    for (const auto& [screen, next] : screens)
      script += "shot " + f.dir + "/" + screen + ".png\n" + next;
    const std::string votes_path = f.dir + "/" + votes;
    std::filesystem::create_directories(std::filesystem::path(votes_path).parent_path());
    const auto r = vote(f, write_script(f, "s.txt", script),
                        {"--participant", "P1", "--version", "1", "--votes", votes_path});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find("state=save-failed") != std::string::npos);
    CHECK(r.out.find("state=end") != std::string::npos);
    CHECK(lf::read_votes_file(votes_path).size() == 5);  // T1 and the four test trials
    // The operator learns the path on the terminal.
    CHECK(r.out.find("votes saved in this run to " + votes_path) != std::string::npos);
    return f.dir;
  };
  const std::string a = run("cli-operator-a", "fixture", "votes.csv");
  const std::string b =
      run("cli-operator-b", "fixture", "operator/a-much-longer-folder-name/P1-session-votes.csv");
  const std::string c = run("cli-operator-c", "another-study", "votes.csv");
  const lf::CompareTolerance exact{0, 0, 0};
  for (const auto& step : screens) {
    const std::string& screen = step.first;
    CAPTURE(screen);
    const lf::Image shot_a = lf::load_image(a + "/" + screen + ".png");
    const auto ab = lf::compare_images(lf::load_image(b + "/" + screen + ".png"), shot_a, exact);
    CHECK_MESSAGE(ab.pass, "another votes path changed the screen: " << ab.summary());
    const lf::Image shot_c = lf::load_image(c + "/" + screen + ".png");
    REQUIRE(shot_c.width() == shot_a.width());
    REQUIRE(shot_c.height() == shot_a.height());
    // Rows where another session name changed something.
    int first_row = shot_a.height(), changed = 0;
    for (int y = 0; y < shot_a.height(); ++y)
      for (int x = 0; x < shot_a.width(); ++x)
        for (int ch = 0; ch < 3; ++ch)
          if (shot_a.get(x, y, ch) != shot_c.get(x, y, ch)) {
            first_row = std::min(first_row, y), ++changed;
            x = shot_a.width(), ch = 3;  // next row
          }
    if (screen == "start") {
      CHECK(changed > 0);                        // the operator line names the session
      CHECK(first_row >= shot_a.height() - 24);  // ... and only it, at the foot (450 lines)
    } else {
      CHECK_MESSAGE(changed == 0,
                    "the session's name is on the participant's screen, from row " << first_row);
    }
  }
}
