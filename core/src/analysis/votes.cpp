#include "lfview/analysis/votes.hpp"

#include <map>
#include <set>
#include <tuple>

#include "lfview/study/vote_row.hpp"
#include "lfview/util/csv.hpp"
#include "lfview/util/error.hpp"

namespace lf::analysis {
namespace {

// "" or why the record is not a vote; the row itself is checked by lf::parse_vote_row.
std::string to_vote(const CsvRecord& rec, VoteRecord& v) {
  VoteRow row;
  if (std::string problem = parse_vote_row(rec, row); !problem.empty()) return problem;
  v.participant = row.participant, v.session = row.session, v.version = rec.fields[2],
  v.trial = row.trial;
  v.pair_id = row.pair_id, v.left = row.left, v.right = row.right;
  v.order = row.order == "XY" ? Order::XY : Order::YX;
  v.score = row.score;
  v.rt_ms = row.rt_ms;
  return "";
}

}  // namespace

void parse_votes_text(std::string_view text, const std::string& file, VoteTable& table) {
  const std::vector<CsvRecord> recs = parse_csv(text);
  table.files.push_back(file);
  require_votes_header(recs, file);
  for (size_t i = 1; i < recs.size(); ++i) {
    VoteRecord v;
    v.file = file;
    v.line = recs[i].line;
    const std::string problem = to_vote(recs[i], v);
    if (problem.empty())
      table.votes.push_back(std::move(v));
    else
      table.bad.push_back({file, recs[i].line, problem});
  }
}

void check_consistency(VoteTable& table) {
  // pair_id -> (A, B) as first seen; (session, participant, pair, order) -> line.
  std::map<std::pair<std::string, std::string>, const VoteRecord*> pairs;
  std::map<std::tuple<std::string, std::string, std::string, int>, const VoteRecord*> seen;
  std::vector<VoteRecord> kept;
  std::vector<BadRow> bad;
  for (const VoteRecord& v : table.votes) {
    const auto key = std::make_pair(v.session, v.pair_id);
    auto [it, fresh] = pairs.emplace(key, &v);
    if (!fresh && (it->second->image_a() != v.image_a() || it->second->image_b() != v.image_b())) {
      bad.push_back({v.file, v.line,
                     "pair '" + v.pair_id + "' shows '" + v.image_a() + "' and '" + v.image_b() +
                         "', but " + it->second->file + ":" + std::to_string(it->second->line) +
                         " showed '" + it->second->image_a() + "' and '" + it->second->image_b() +
                         "'"});
      continue;
    }
    const auto vote_key =
        std::make_tuple(v.session, v.participant, v.pair_id, static_cast<int>(v.order));
    auto [jt, first] = seen.emplace(vote_key, &v);
    if (!first && !v.training()) {
      bad.push_back({v.file, v.line,
                     "participant '" + v.participant + "' already voted pair '" + v.pair_id + "' " +
                         (v.order == Order::XY ? "XY" : "YX") + " at " + jt->second->file + ":" +
                         std::to_string(jt->second->line)});
      continue;
    }
    kept.push_back(v);
  }
  table.votes = std::move(kept);
  table.bad.insert(table.bad.end(), bad.begin(), bad.end());
}

VoteTable read_votes(const std::vector<std::string>& files) {
  if (files.empty()) throw InputError("no votes file given");
  VoteTable t;
  std::set<std::string> unique;
  for (const auto& f : files) {
    if (!unique.insert(f).second) throw InputError("votes file '" + f + "' is given twice");
    parse_votes_text(read_text_file(f), f, t);
  }
  check_consistency(t);
  return t;
}

}  // namespace lf::analysis
