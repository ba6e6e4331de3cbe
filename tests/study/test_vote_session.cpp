// Everything checked before the first pair: session, images, votes file,
// participant, version and the resume point.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "lfview/study/vote_session.hpp"
#include "lfview/util/error.hpp"
#include "support/vote_fixture.hpp"

namespace {

std::string error_of(const lf::VoteRequest& req) {
  try {
    lf::prepare_vote(req);
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

// Saves the first `n` trials of a prepared vote with score 1.
void vote_n(lf::PreparedVote& p, size_t n) {
  for (size_t i = p.first; i < p.first + n; ++i) {
    const lf::Trial& t = p.schedule[i];
    REQUIRE(p.votes->save({p.participant, p.session->name, p.version, t.label, t.pair_id,
                           lf::order_name(t.order), t.left->path, t.right->path, 1, 100, "x"}));
  }
}

}  // namespace

TEST_CASE("vote session: a valid session is prepared, the votes file created with its header") {
  const auto f = lftest::make_vote_fixture("prep-ok");
  lf::PreparedVote p = lf::prepare_vote({f.session_path, "", {}, "", {}, nullptr});
  CHECK(p.participant == "P001");
  CHECK(p.version == 1);
  CHECK(p.first == 0);
  CHECK(p.schedule.size() == 5);
  CHECK(p.votes->path() == f.votes_path);
  CHECK(std::filesystem::exists(f.votes_path));
  CHECK(p.image_sizes.at("img-c").width == 60);
  CHECK(p.seed == lf::participant_seed(42, "P001"));
}

TEST_CASE("vote session: new participants get the next free id and the versions in turn") {
  const auto f = lftest::make_vote_fixture("prep-turns");
  std::vector<std::pair<std::string, int>> seen;
  for (int i = 0; i < 3; ++i) {
    lf::PreparedVote p = lf::prepare_vote({f.session_path, "", {}, "", {}, nullptr});
    seen.push_back({p.participant, p.version});
    vote_n(p, 1);
  }
  CHECK(seen == std::vector<std::pair<std::string, int>>{{"P001", 1}, {"P002", 2}, {"P003", 1}});
}

TEST_CASE(
    "vote session: resuming continues after the last recorded vote, in the recorded version") {
  const auto f = lftest::make_vote_fixture("prep-resume");
  {
    lf::PreparedVote p = lf::prepare_vote({f.session_path, "ann", 2, "", {}, nullptr});
    vote_n(p, 3);
  }
  lf::PreparedVote p = lf::prepare_vote({f.session_path, "ann", {}, "", {}, nullptr});
  CHECK(p.version == 2);
  CHECK(p.first == 3);
  CHECK(p.schedule[p.first].label == "3");
  p.votes.reset();  // release the lock, as the process would on exit
  CHECK(error_of({f.session_path, "ann", 1, "", {}, nullptr})
            .find("--version 1: participant ann already voted in version 2 of session fixture") !=
        std::string::npos);
  p = lf::prepare_vote({f.session_path, "ann", {}, "", {}, nullptr});
  vote_n(p, 2);
  p.votes.reset();
  CHECK(error_of({f.session_path, "ann", {}, "", {}, nullptr})
            .find("participant ann has already voted all 5 presentations of session fixture") !=
        std::string::npos);
}

TEST_CASE("vote session: rows that do not fit the schedule are reported with their line") {
  const auto f = lftest::make_vote_fixture("prep-mismatch");
  std::ofstream(f.votes_path) << lf::kVotesHeader << "\n"
                              << "ann,fixture,1,T1,train-1,XY,img-d.png,img-a.png,0,10,x\n"
                              << "ann,fixture,1,1,p3,XY,img-d.png,img-e.png,0,10,x\n";
  const std::string e = error_of({f.session_path, "ann", {}, "", {}, nullptr});
  CHECK(e.find(f.votes_path +
               ":3: participant ann, trial 1 is pair p3 XY, but the schedule's 2th presentation is "
               "trial 1, pair p1") != std::string::npos);
}

TEST_CASE(
    "vote session: every problem is reported before the session starts, with file and reason") {
  SUBCASE("a missing image, and a corrupt one") {
    const auto f = lftest::make_vote_fixture("prep-img");
    std::filesystem::remove(f.dir + "/img-c.png");
    std::ofstream(f.dir + "/img-e.png") << "not a png";
    const std::string e = error_of({f.session_path, "", {}, "", {}, nullptr});
    CHECK(e.find(f.session_path + ": images[2] \"img-c\": cannot open '" + f.dir + "/img-c.png'") !=
          std::string::npos);
    CHECK(e.find("(and 1 more images fail)") != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(f.votes_path));  // nothing created for an invalid session
  }
  SUBCASE("a malformed session file") {
    const auto f = lftest::make_vote_fixture(
        "prep-bad", [](nlohmann::json& j) { j["tests"][0]["pairs"][0].erase("b"); });
    CHECK(error_of({f.session_path, "", {}, "", {}, nullptr})
              .find(f.session_path + ": tests[0].pairs[0].b: missing") != std::string::npos);
  }
  SUBCASE("an unknown version, a bad participant id, a foreign votes file") {
    const auto f = lftest::make_vote_fixture("prep-args");
    CHECK(error_of({f.session_path, "", 7, "", {}, nullptr}).find("--version 7:") !=
          std::string::npos);
    CHECK(error_of({f.session_path, "a,b", {}, "", {}, nullptr})
              .find("--participant \"a,b\": not an identifier") != std::string::npos);
    std::ofstream(f.dir + "/other.csv") << "x,y\n";
    CHECK(error_of({f.session_path, "", {}, f.dir + "/other.csv", {}, nullptr})
              .find("other.csv:1: the header is 'x,y'") != std::string::npos);
  }
}

TEST_CASE("vote session: default votes path") {
  CHECK(lf::default_votes_path("a/b/session.json") == "a/b/session-votes.csv");
  CHECK(lf::default_votes_path("s") == "s-votes.csv");
  CHECK(lf::next_free_participant({}) == "P001");
}

TEST_CASE("vote session: a dry run reads the votes file but creates nothing") {
  const auto f = lftest::make_vote_fixture("prep-dry");
  lf::VoteRequest req{f.session_path, "", {}, "", {}, nullptr};
  req.dry_run = true;
  lf::PreparedVote p = lf::prepare_vote(req);
  CHECK(p.votes == nullptr);
  CHECK(p.participant == "P001");
  CHECK_FALSE(std::filesystem::exists(f.votes_path));
  {
    lf::PreparedVote real = lf::prepare_vote({f.session_path, "", {}, "", {}, nullptr});
    vote_n(real, 2);
  }
  p = lf::prepare_vote(req);
  CHECK(p.participant == "P002");
  CHECK(p.version == 2);
}

TEST_CASE(
    "vote session: an adaptive session's first choice for a new participant uses the earlier "
    "participants' votes") {
  // P0 has answered one pair four times, unanimously; P1's first trial is then the other pair
  // (the one least known), whichever pair P0 answered. Were P0's rows not seen, P1's choice
  // would be the same in both runs (same seed, same participant, no data).
  auto first_choice_after = [](const std::string& answered) {
    const auto f = lftest::make_vote_fixture("prep-adaptive-" + answered, [](nlohmann::json& j) {
      j["design"] = "adaptive";
      j["budget"] = 4;
    });
    {
      lf::PreparedVote p0 = lf::prepare_vote({f.session_path, "P0", 1, "", {}, nullptr});
      vote_n(p0, 1);  // the practice pair
      const bool p1 = answered == "p1";
      const std::string a = p1 ? "img-a.png" : "img-d.png", b = p1 ? "img-b.png" : "img-e.png";
      for (int k = 0; k < 4; ++k)
        REQUIRE(p0.votes->save({"P0", "fixture", 1, std::to_string(k + 1), answered,
                                k % 2 ? "YX" : "XY", k % 2 ? b : a, k % 2 ? a : b, k % 2 ? -3 : 3,
                                900, "x"}));
    }
    lf::PreparedVote p1 = lf::prepare_vote({f.session_path, "P1", 1, "", {}, nullptr});
    REQUIRE(p1.chooser);
    return p1.chooser->next().pair_id;
  };
  CHECK(first_choice_after("p1") == "p3");
  CHECK(first_choice_after("p3") == "p1");
}
