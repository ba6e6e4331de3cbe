#pragma once
// The one strict JSON reader of session, plan and scene files (docs/json-files.md).
//
// parse_json() turns text into a document or one InputError with the place:
// a syntax error names the line and column, a number too large for a double
// ("seed": 1e400) and a key given twice name the member. No text of the JSON
// library ever reaches a message.
//
// JsonPlace reads a document value by value: each accessor checks the type
// and the range before any conversion (1e20 is never cast to int), and a
// problem is "SOURCE: PLACE: expected WHAT, got VALUE", e.g.
// "plan.json: tests[1].images[0].ps: expected an integer 1..999, got 3.5".
// Integers are JSON numbers with an integral value: 3 and 3.0 are both 3.
// Problems go to a JsonProblems: thrown at the first (sessions, scenes) or
// collected and thrown together (plans list all their problems at once).
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace lf {

// Parses `text` strictly (one value, no trailing text, no duplicate keys, at
// most 256 levels deep). `source` names it in messages. Throws InputError.
nlohmann::json parse_json(const std::string& text, const std::string& source);
// Reads and parses a file; `what` says what it is in the "cannot open" message.
nlohmann::json load_json_file(const std::string& path, const std::string& what);

class JsonProblems {
 public:
  enum class Mode { ThrowFirst, Collect };
  explicit JsonProblems(std::string source, Mode mode = Mode::ThrowFirst)
      : source_(std::move(source)), mode_(mode) {}

  // "SOURCE: WHERE: problem" (WHERE may be empty: the whole document).
  void add(const std::string& where, const std::string& problem);
  bool any() const { return !lines_.empty(); }
  void throw_if_any() const;  // all collected problems, one per line
  const std::string& source() const { return source_; }

 private:
  std::string source_;
  Mode mode_;
  std::vector<std::string> lines_;
};

// One value of a document and its place ("tests[1].images[0].ps"). A place
// for a member that is absent is "missing": its accessors give nullopt
// without a further problem (a required member was reported once, by
// required()).
class JsonPlace {
 public:
  JsonPlace(const nlohmann::json& value, JsonProblems& problems, std::string where = "");

  const nlohmann::json& value() const { return *value_; }
  const std::string& where() const { return where_; }
  bool missing() const { return missing_; }
  JsonProblems& problems() const { return *problems_; }
  void fail(const std::string& problem) const;  // throws in ThrowFirst mode

  bool has(const std::string& key) const;
  JsonPlace member(const std::string& key) const;    // optional: missing if absent
  JsonPlace required(const std::string& key) const;  // reports "missing" if absent
  JsonPlace operator[](const std::string& key) const { return required(key); }
  JsonPlace operator[](size_t index) const;
  std::vector<std::string> keys() const;  // of an object, in file order

  // An object whose keys are all in `allowed` (each unknown key is a problem).
  // False if it is not an object or has an unknown key.
  bool object(std::initializer_list<const char*> allowed) const;
  bool object(const std::vector<std::string>& allowed) const;
  // An array of min..max elements; its size, or nullopt.
  std::optional<size_t> array(size_t min = 0,
                              size_t max = std::numeric_limits<size_t>::max()) const;
  std::optional<std::string> string() const;
  std::optional<bool> boolean() const;
  std::optional<int64_t> integer(int64_t lo, int64_t hi) const;
  std::optional<uint64_t> unsigned_integer() const;  // 0..2^64-1 (seeds)
  std::optional<double> number(double lo = -std::numeric_limits<double>::max(),
                               double hi = std::numeric_limits<double>::max()) const;

  // The value as a message shows it: 3.5, "abc", true, null, an array, an object.
  std::string got() const;

 private:
  JsonPlace(JsonProblems& problems, std::string where);  // a missing member
  std::string child(const std::string& key) const;
  bool present() const { return !missing_; }

  const nlohmann::json* value_;
  JsonProblems* problems_;
  std::string where_;
  bool missing_ = false;
};

}  // namespace lf
