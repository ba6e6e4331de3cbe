#pragma once
// Adapters from the column layouts of the outside data sets in
// ../shared/data/pc/ (see its README) to the analysis types. Tests only.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "lfview/analysis/thurstone.hpp"
#include "lfview/util/csv.hpp"
#include "support/run_command.hpp"

namespace pctest {

// Binary choices: one row per trial with condition A, B and whether A won.
struct Choice {
  std::string observer, group, a, b;
  bool a_selected;
};

// Whether the outside data set is there (../shared is not part of the repo;
// the tests that need it are reported as skipped without it: LFTEST_SKIP).
inline bool present(const std::string& file) {
  return std::filesystem::exists(lftest::shared_path("data/pc/" + file));
}

inline std::vector<lf::CsvRecord> records(const std::string& file) {
  auto recs = lf::parse_csv(lf::read_text_file(lftest::shared_path("data/pc/" + file)));
  recs.erase(recs.begin());  // header
  return recs;
}

// pwcmp_ex3_tmo_cmp_data.csv: observer, session_id, scene, condition_A,
// condition_B, is_A_selected, criterion.
inline std::vector<Choice> tone_mapping_choices() {
  std::vector<Choice> out;
  for (const auto& r : records("pwcmp_ex3_tmo_cmp_data.csv"))
    out.push_back(
        {r.fields.at(0), r.fields.at(2), r.fields.at(3), r.fields.at(4), r.fields.at(5) == "1"});
  return out;
}

// lukas_sharpening_pc.csv: observer, content, condition_A, condition_B,
// is_A_selected.
inline std::vector<Choice> sharpening_choices() {
  std::vector<Choice> out;
  for (const auto& r : records("lukas_sharpening_pc.csv"))
    out.push_back(
        {r.fields.at(0), r.fields.at(1), r.fields.at(2), r.fields.at(3), r.fields.at(4) == "1"});
  return out;
}

// Sorted unique values of a field.
template <class F>
std::vector<std::string> unique_sorted(const std::vector<Choice>& cs, F field) {
  std::map<std::string, int> m;
  for (const auto& c : cs) field(c, m);
  std::vector<std::string> out;
  for (auto& [k, v] : m) out.push_back(k);
  return out;
}

inline int index_of(const std::vector<std::string>& v, const std::string& s) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] == s) return static_cast<int>(i);
  return -1;
}

}  // namespace pctest
