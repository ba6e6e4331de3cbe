// Reading votes files: RFC 4180 fields, bad rows with file and line, rows
// that only together are wrong (a pair changing images, a repeated vote).
#include <doctest/doctest.h>

#include "lfview/analysis/votes.hpp"
#include "lfview/util/csv.hpp"
#include "lfview/util/error.hpp"

using namespace lf::analysis;
using lf::csv_field;
using lf::parse_csv;

namespace {
const std::string kHeader = std::string(kVotesHeaderLine) + "\n";
const std::string kTail = ",1000,2026-01-01T00:00:00.000Z";
}  // namespace

TEST_CASE("votes: CSV fields may be quoted, hold commas, quotes and CRLF line ends") {
  const auto r = parse_csv("a,\"b,c\",\"say \"\"hi\"\"\"\r\n\r\nx,,\"multi\nline\"\n");
  REQUIRE(r.size() == 2);
  CHECK(r[0].fields == std::vector<std::string>{"a", "b,c", "say \"hi\""});
  CHECK(r[1].line == 3);
  CHECK(r[1].fields == std::vector<std::string>{"x", "", "multi\nline"});
  CHECK(parse_csv("\"open")[0].error == "unterminated quoted field");
  CHECK(csv_field("a,b") == "\"a,b\"");
  CHECK(csv_field("plain") == "plain");
}

TEST_CASE("votes: good rows are read, YX rows know their images A and B") {
  VoteTable t;
  parse_votes_text(kHeader + "p1,s,1,1,ab,XY,a.png,b.png,2" + kTail +
                       "\np1,s,1,2,ab,YX,b.png,a.png,-1" + kTail +
                       "\np1,s,1,T1,tr,XY,a.png,c.png,0" + kTail + "\n",
                   "v.csv", t);
  REQUIRE(t.bad.empty());
  REQUIRE(t.votes.size() == 3);
  CHECK(t.votes[1].order == Order::YX);
  CHECK(t.votes[1].image_a() == "a.png");
  CHECK(t.votes[1].normalized() == 1);
  CHECK(t.votes[2].training());
}

TEST_CASE("votes: malformed rows are reported with file and line") {
  VoteTable t;
  parse_votes_text(kHeader + "p1,s,1,1,ab,XY,a.png,b.png,2" + kTail + "\n" +  // line 2: fine
                       "p1,s,1,2,ab,XY,a.png,b.png\n" +                       // 3: 8 columns
                       "p1,s,1,3,cd,XY,c.png,d.png,4" + kTail + "\n" +        // 4: score
                       "p1,s,1,4,cd,ZZ,c.png,d.png,1" + kTail + "\n" +        // 5: order
                       "p1,s,1,5,cd,XY,c.png,d.png,1.5" + kTail + "\n",       // 6: not an integer
                   "bad.csv", t);
  REQUIRE(t.bad.size() == 4);
  CHECK(t.bad[0].message().rfind("bad.csv:3: 8 columns, expected 11", 0) == 0);
  CHECK(t.bad[1].message() == "bad.csv:4: score '4' is not an integer in -3..3");
  CHECK(t.bad[2].message() == "bad.csv:5: order 'ZZ' is not XY or YX");
  CHECK(t.bad[3].line == 6);
  CHECK(t.votes.size() == 1);
}

TEST_CASE("votes: a wrong header is not a votes file") {
  VoteTable t;
  CHECK_THROWS_WITH_AS(parse_votes_text("participant,score\np,1\n", "x.csv", t),
                       doctest::Contains("x.csv:1: the header"), lf::InputError);
  CHECK_THROWS_AS(parse_votes_text("", "empty.csv", t), lf::InputError);
}

TEST_CASE("votes: a pair that changes its images and a repeated vote are bad rows") {
  VoteTable t;
  parse_votes_text(kHeader + "p1,s,1,1,ab,XY,a.png,b.png,2" + kTail +
                       "\np2,s,1,1,ab,XY,a.png,c.png,2" + kTail + "\np1,s,1,2,ab,XY,a.png,b.png,1" +
                       kTail + "\np1,s,1,3,ab,YX,b.png,a.png,1" + kTail + "\n",
                   "v.csv", t);
  check_consistency(t);
  REQUIRE(t.bad.size() == 2);
  CHECK(t.bad[0].line == 3);
  CHECK(t.bad[0].reason.find("but v.csv:2 showed") != std::string::npos);
  CHECK(t.bad[1].line == 4);
  CHECK(t.bad[1].reason.find("already voted pair 'ab' XY at v.csv:2") != std::string::npos);
  CHECK(t.votes.size() == 2);
}
