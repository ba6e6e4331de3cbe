#include "lfview/study/vote_row.hpp"

#include <charconv>

#include "lfview/util/error.hpp"

namespace lf {
namespace {

constexpr size_t kColumns = 11;

bool parse_int(const std::string& s, int64_t& out) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, out);
  return !s.empty() && ec == std::errc() && p == e;
}

}  // namespace

std::string format_vote_row(const VoteRow& r) {
  std::string s;
  for (const std::string& f :
       {r.participant, r.session, std::to_string(r.version), r.trial, r.pair_id, r.order, r.left,
        r.right, std::to_string(r.score), std::to_string(r.rt_ms), r.time_utc}) {
    if (!s.empty()) s += ',';
    s += csv_field(f);
  }
  s += '\n';
  return s;
}

void require_votes_header(const std::vector<CsvRecord>& records, const std::string& source) {
  if (records.empty())
    throw InputError(source + ": empty, expected the header '" + std::string(kVotesHeader) + "'");
  std::string header;
  for (const auto& f : records[0].fields) header += (header.empty() ? "" : ",") + f;
  if (header != kVotesHeader)
    throw InputError(source + ":" + std::to_string(records[0].line) + ": the header is '" + header +
                     "', expected '" + kVotesHeader + "' (not an lfview votes file?)");
}

std::string parse_vote_row(const CsvRecord& rec, VoteRow& r) {
  if (!rec.error.empty()) return rec.error;
  const auto& f = rec.fields;
  if (f.size() != kColumns)
    return std::to_string(f.size()) + " columns, expected " + std::to_string(kColumns) + " (" +
           kVotesHeader + ")";
  int64_t version = 0, score = 0, rt = 0;
  if (f[0].empty()) return "empty participant";
  if (!parse_int(f[2], version) || version < 1 || version > INT32_MAX)
    return "version '" + f[2] + "' is not a number >= 1";
  if (f[3].empty()) return "empty trial";
  if (f[4].empty()) return "empty pair_id";
  if (f[5] != "XY" && f[5] != "YX") return "order '" + f[5] + "' is not XY or YX";
  if (f[6].empty() || f[7].empty()) return "empty image path";
  if (f[6] == f[7]) return "the same image '" + f[6] + "' on both sides";
  if (!parse_int(f[8], score) || score < -3 || score > 3)
    return "score '" + f[8] + "' is not an integer in -3..3";
  if (!parse_int(f[9], rt) || rt < 0) return "rt_ms '" + f[9] + "' is not an integer >= 0";
  r = VoteRow{f[0], f[1], int(version), f[3], f[4],  f[5],
              f[6], f[7], int(score),   rt,   f[10], rec.line};
  return "";
}

}  // namespace lf
