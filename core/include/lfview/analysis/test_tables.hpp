#pragma once
// The thesis's tables for one test (chapter 6): presentations, groups, the
// algorithm comparison (tables 9, 10, 32, 33, 41, 42), and per content the
// pair combinations and each image's winning pairs (tables 11-24, 25-30,
// 34-39) with their average over contents (tables 31, 40).
#include <optional>
#include <string>
#include <vector>

#include "lfview/analysis/design.hpp"
#include "lfview/analysis/thesis_stats.hpp"

namespace lf::analysis {

struct PresentationRow {
  int pair = 0;
  Order order = Order::XY;
  PresentationStats stats;
};

struct GroupRow {
  int pair = 0;
  std::optional<PresentationStats> xy, yx;
  GroupStats stats;
};

// One line of the algorithm comparison: a "class" is an algorithm (with a
// session) or a side, image A or B (without one).
struct ClassRow {
  std::string name;
  std::string side;          // "-" all its images were A, "+" all B, "" mixed
  double winning_pairs = 0;  // presentations won (draws in their own row)
  double share = 0;          // % of the test's presentations
  double confidence = 0;     // AC: mean IC over the presentations it won (NaN: none)
  int winning_groups = 0;
  double group_share = 0;
};

struct ImageWins {
  int stimulus = 0;
  std::string label;         // the parameters that vary in this content, or the image label
  double winning_pairs = 0;  // draws count 1/2
  double share = 0;          // % of the content's presentations
};

struct ContentTables {
  int content = 0;
  std::vector<int> groups;        // indices into TestTables::groups (table 11 shape)
  std::vector<ImageWins> images;  // table 12 / 25 shape, ordered by parameter value
  int presentations = 0;
  std::vector<std::string> varied;  // parameter names that vary between its images
};

// Average of the per-content shares (tables 31, 40): by parameter label when
// every content has the same labels, else by level (rank of the varied
// parameter) among contents with the same number of levels.
struct AverageRow {
  std::string label;
  double share = 0;  // mean of the contents' percentages
  int contents = 0;
};
struct AverageTable {
  std::string title;  // e.g. "contents with 3 levels" or "all contents"
  std::vector<AverageRow> rows;
};

struct TestTables {
  int test = 0;
  bool compares_classes = false;  // algorithm comparison (or A/B without a session)
  std::vector<PresentationRow> presentations;
  std::vector<GroupRow> groups;
  // Algorithm comparison.
  std::vector<ClassRow> classes;
  ClassRow draws;  // presentations without a winner (name "Draw")
  int inconclusive_groups = 0, draw_groups = 0;
  double overall_score = 0;  // OS: mean IS of all presentations (eq. 46)
  // Per content.
  std::vector<ContentTables> contents;
  std::vector<AverageTable> averages;
};

// The class of a stimulus in a test (its algorithm, or "A"/"B" by side).
TestTables test_tables(const Dataset& data, int test);

}  // namespace lf::analysis
