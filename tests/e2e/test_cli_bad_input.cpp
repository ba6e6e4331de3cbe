// Issue 16's "Bad input" list end to end: each is one line on stderr naming
// what is wrong, exit status 2, checked before any work and leaving no file.
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>

#include "lfview/image/image_io.hpp"
#include "lfview/study/vote_session.hpp"
#include "support/run_command.hpp"
#include "support/test_images.hpp"
#include "support/vote_fixture.hpp"

namespace fs = std::filesystem;

namespace {

// One line, exit 2, the command's prefix and every given part of the message.
void check_one_line_error(const std::vector<std::string>& args,
                          const std::vector<std::string>& message_has) {
  const auto r = lftest::run_lfview_expecting_one_line_error(args);
  INFO("stderr: " << r.err);
  CHECK(r.err.rfind("lfview " + args[0] + ": ", 0) == 0);
  for (const auto& s : message_has) CHECK(r.err.find(s) != std::string::npos);
}

}  // namespace

TEST_CASE("a directory given as an input file is named as such") {
  const std::string dir = lftest::scratch_dir("bad_input_dir");
  const std::string d = dir + "/d.png", out = dir + "/out.png";
  fs::create_directory(d);
  check_one_line_error({"render", d, "--mi", "5", "-o", out}, {"FILE '" + d + "': is a directory"});
  check_one_line_error({"info", d, "--mi", "5"}, {"FILE '" + d + "': is a directory"});
  check_one_line_error({"depth", d, "--mi", "5", "-o", dir + "/k.csv"}, {"is a directory"});
  check_one_line_error({"synth", d, "-o", out}, {"SCENE '" + d + "': is a directory"});
  check_one_line_error({"vote", d, "--print-schedule"}, {"SESSION '" + d + "': is a directory"});
  check_one_line_error({"batch", d, "-o", dir + "/stimuli"}, {"PLAN '" + d + "': is a directory"});
  check_one_line_error({"render", "demo", "--algo", "dm", "--kmap", d, "-o", out},
                       {"--kmap '" + d + "'"});
  check_one_line_error({"shot", "--script", d, "-o", out},
                       {"--script '" + d + "': is a directory"});
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(dir + "/stimuli"));
}

TEST_CASE("a directory as -o is refused before the work, and so is a missing folder") {
  const std::string dir = lftest::scratch_dir("bad_input_out");
  const std::string d = dir + "/d.png";
  fs::create_directory(d);
  check_one_line_error({"render", "demo", "-o", d},
                       {"-o '" + d + "': cannot write: it is a directory"});
  check_one_line_error({"synth", "plane", "-o", d}, {"-o '" + d + "'", "is a directory"});
  fs::create_directory(dir + "/d.csv");
  check_one_line_error({"depth", "demo", "-o", dir + "/d.csv"}, {"is a directory"});
  check_one_line_error({"shot", "-o", d}, {"-o '" + d + "'", "is a directory"});
  check_one_line_error({"render", "demo", "-o", dir + "/nodir/x.png"},
                       {"the folder '" + dir + "/nodir' does not exist"});
  check_one_line_error({"synth", "plane", "-o", dir + "/nodir/x.png"}, {"does not exist"});
  lftest::write_text(dir + "/file", "x");
  check_one_line_error({"analyze", std::string(LFVIEW_SOURCE_DIR) + "/examples/analysis/votes.csv",
                        "-o", dir + "/file"},
                       {"-o '" + dir + "/file': cannot write: it is a file; expected a folder"});
  CHECK(fs::is_empty(d));
  CHECK_FALSE(fs::exists(dir + "/x-k.csv"));
}

TEST_CASE("synth: nan, inf and 0 are refused with the valid range") {
  const std::string dir = lftest::scratch_dir("bad_input_synth");
  const std::string out = dir + "/s.png";
  check_one_line_error({"synth", "plane", "--noise", "nan", "-o", out},
                       {"--noise nan: must be a number 0..10000"});
  check_one_line_error({"synth", "plane", "--noise", "inf", "-o", out},
                       {"--noise inf: must be a number 0..10000"});
  check_one_line_error({"synth", "plane", "--noise", "-1", "-o", out}, {"--noise -1"});
  check_one_line_error({"synth", "plane", "--vignetting", "nan", "-o", out},
                       {"--vignetting nan: must be a number 0..1"});
  check_one_line_error({"synth", "plane", "--scale", "0", "-o", out},
                       {"--scale 0: must be an integer 1..4096"});
  check_one_line_error({"synth", "plane", "--seed", "1e30", "-o", out},
                       {"--seed 1e30: must be an integer"});
  check_one_line_error({"synth", "plane", "--mi", "1e300", "-o", out}, {"--mi '1e300'"});
  CHECK_FALSE(fs::exists(out));
  // The message stays short: no 300-digit number.
  const auto r = lftest::run_lfview({"synth", "plane", "--noise", "inf", "-o", out});
  CHECK(r.err.size() < 100);
}

TEST_CASE("shot on a missing file fails instead of taking a picture of the error screen") {
  const std::string dir = lftest::scratch_dir("bad_input_shot");
  check_one_line_error({"shot", dir + "/missing.png", "--mi", "5", "-o", dir + "/shot.png"},
                       {"FILE '" + dir + "/missing.png': cannot open"});
  CHECK_FALSE(fs::exists(dir + "/shot.png"));
}

TEST_CASE("shot on a corrupt image, a non-image, a FIFO or a directory is one line and exit 2") {
  const std::string dir = lftest::scratch_dir("bad_input_shot_files");
  lf::save_png(dir + "/good.png", lftest::random_image(40, 30, 3, 8, 1));
  const std::string png = lftest::read_text(dir + "/good.png");
  lftest::write_text(dir + "/cut.png", png.substr(0, png.size() * 2 / 3));
  lftest::write_text(dir + "/text.png", "not an image\n");
  REQUIRE(mkfifo((dir + "/fifo.png").c_str(), 0600) == 0);
  fs::create_directory(dir + "/folder.png");
  const std::string out = dir + "/shot.png";
  check_one_line_error({"shot", dir + "/cut.png", "--mi", "5", "-o", out},
                       {"'" + dir + "/cut.png' is a truncated PNG"});
  check_one_line_error({"shot", dir + "/text.png", "--mi", "5", "-o", out},
                       {"'" + dir + "/text.png' is not an image"});
  check_one_line_error({"shot", dir + "/fifo.png", "--mi", "5", "-o", out}, {"is a FIFO"});
  check_one_line_error({"shot", dir + "/folder.png", "--mi", "5", "-o", out}, {"is a directory"});
  // Opened by the script, too.
  check_one_line_error({"shot", "--do", "open " + dir + "/cut.png 5", "-o", out},
                       {"is a truncated PNG"});
  CHECK_FALSE(fs::exists(out));
  // The good file still gives its shot.
  CHECK(lftest::run_lfview({"shot", dir + "/good.png", "--mi", "5", "-o", out}).exit_code == 0);
}

TEST_CASE("vote: the session is checked before the display") {
  const auto f = lftest::make_vote_fixture("bad-input-vote-order");
  lftest::write_text(f.session_path, "{}");
  // No --script and (in the test environment) maybe no display: either way
  // the session's problem is what is reported.
  const auto r = lftest::run_lfview({"vote", f.session_path});
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("no display") == std::string::npos);
  CHECK(r.err.find(f.session_path) != std::string::npos);
  CHECK_FALSE(fs::exists(f.votes_path));
}

TEST_CASE("vote --print-schedule checks the votes file's folder") {
  const auto f = lftest::make_vote_fixture("bad-input-vote-nodir");
  check_one_line_error(
      {"vote", f.session_path, "--print-schedule", "--votes", f.dir + "/nodir/votes.csv"},
      {"--votes '" + f.dir + "/nodir/votes.csv'", "does not exist"});
  fs::create_directory(f.dir + "/v.csv");
  check_one_line_error({"vote", f.session_path, "--print-schedule", "--votes", f.dir + "/v.csv"},
                       {"is a directory"});
  CHECK_FALSE(fs::exists(f.dir + "/nodir"));
}

TEST_CASE("vote --print-schedule prints the schedule of a finished participant") {
  const auto f = lftest::make_vote_fixture("bad-input-vote-finished");
  {
    lf::PreparedVote p = lf::prepare_vote({f.session_path, "ann", {}, "", {}, nullptr});
    for (const lf::Trial& t : p.schedule)
      REQUIRE(p.votes->save({p.participant, p.session->name, p.version, t.label, t.pair_id,
                             lf::order_name(t.order), t.left->path, t.right->path, 1, 100, "x"}));
  }
  const auto r =
      lftest::run_lfview({"vote", f.session_path, "--participant", "ann", "--print-schedule"});
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.out.find("participant ann, version 1") != std::string::npos);
  CHECK(r.out.find("finished (all 5 voted)") != std::string::npos);
  CHECK(r.out.find("trial,test,pair_id,order,left,right\n") != std::string::npos);
  // Voting itself still refuses: there is nothing left to vote.
  const auto v =
      lftest::run_lfview({"vote", f.session_path, "--participant", "ann", "--script", "/dev/null"});
  CHECK(v.exit_code == 2);
  CHECK(v.err.find("has already voted all 5") != std::string::npos);
}

TEST_CASE("viewer values beyond int are refused before any conversion") {
  const std::string dir = lftest::scratch_dir("bad_input_viewer");
  check_one_line_error({"shot", "--ps", "3e9", "-o", dir + "/s.png"},
                       {"set ps 3e9: must be an integer 1..65535"});
  check_one_line_error({"shot", "--pov", "0,3e9", "-o", dir + "/s.png"},
                       {"set pov 3e9", "-65535..65535"});
  check_one_line_error({"shot", "--sigma", "nan", "-o", dir + "/s.png"},
                       {"set sigma nan: must be a number"});
  // --mi is checked before anything loads (also when only the demo is shown),
  // and by view before it looks for a display.
  check_one_line_error({"shot", "--mi", "3e9", "-o", dir + "/s.png"}, {"--mi '3e9'", "1..65535"});
  check_one_line_error({"view", "--mi", "2147483648"}, {"--mi '2147483648'", "1..65535"});
  CHECK_FALSE(fs::exists(dir + "/s.png"));
}
