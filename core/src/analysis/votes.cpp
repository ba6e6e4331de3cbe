#include "lfview/analysis/votes.hpp"

#include <charconv>
#include <map>
#include <set>
#include <tuple>

#include "lfview/analysis/csv.hpp"
#include "lfview/error.hpp"

namespace lf::analysis {
namespace {

constexpr size_t kColumns = 11;

bool parse_int(const std::string& s, long long& out) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  return !s.empty() && ec == std::errc() && p == e;
}

// "" or why the record is not a vote.
std::string to_vote(const CsvRecord& rec, VoteRecord& v) {
  if (!rec.error.empty()) return rec.error;
  const auto& f = rec.fields;
  if (f.size() != kColumns)
    return std::to_string(f.size()) + " columns, expected " + std::to_string(kColumns) + " (" +
           kVotesHeaderLine + ")";
  if (f[0].empty()) return "empty participant";
  if (f[4].empty()) return "empty pair_id";
  if (f[5] == "XY")
    v.order = Order::XY;
  else if (f[5] == "YX")
    v.order = Order::YX;
  else
    return "order '" + f[5] + "' is not XY or YX";
  if (f[6].empty() || f[7].empty()) return "empty image path";
  if (f[6] == f[7]) return "the same image '" + f[6] + "' on both sides";
  long long score = 0;
  if (!parse_int(f[8], score) || score < -3 || score > 3)
    return "score '" + f[8] + "' is not an integer in -3..3";
  v.participant = f[0], v.session = f[1], v.version = f[2], v.trial = f[3], v.pair_id = f[4];
  v.left = f[6], v.right = f[7];
  v.score = static_cast<int>(score);
  return "";
}

}  // namespace

void parse_votes_text(std::string_view text, const std::string& file, VoteTable& table) {
  const std::vector<CsvRecord> recs = parse_csv(text);
  table.files.push_back(file);
  if (recs.empty())
    throw InputError(file + ": empty, expected the header '" + std::string(kVotesHeaderLine) + "'");
  std::string header;
  for (const auto& f : recs[0].fields) header += (header.empty() ? "" : ",") + f;
  if (header != kVotesHeaderLine)
    throw InputError(file + ":" + std::to_string(recs[0].line) + ": the header is '" + header +
                     "', expected '" + kVotesHeaderLine + "' (not a votes file?)");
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
