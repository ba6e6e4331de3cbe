#include "lfview/util/json_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"

namespace lf {
namespace {

using nlohmann::json;

constexpr size_t kMaxDepth = 256;

// Builds the document from nlohmann's SAX events, knowing at every moment the
// place being read: so that an overflowing number or a repeated key can be
// named by its member, which nlohmann's own exceptions do not say.
class PlacedBuilder {
 public:
  json root;
  std::string error_where, error;        // set when parsing stopped
  std::optional<size_t> error_position;  // known when nlohmann reported the error
  bool syntax_error = false;

  bool null() { return put(nullptr); }
  bool boolean(bool v) { return put(v); }
  bool number_integer(json::number_integer_t v) { return put(v); }
  bool number_unsigned(json::number_unsigned_t v) { return put(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return put(v); }
  bool string(json::string_t& v) { return put(std::move(v)); }
  bool binary(json::binary_t&) { return stop(where(), "binary values are not JSON text"); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    if (levels_.back().value->contains(k)) {
      levels_.back().key = k;
      return stop(where(), "the key \"" + k + "\" appears twice in this object");
    }
    levels_.back().key = std::move(k);
    return true;
  }
  bool parse_error(std::size_t position, const std::string& token, const json::exception& e) {
    error_position = position;
    if (e.id == 406) {  // out_of_range.406: a number beyond a double's range
      return stop(where(), "the number " + token + " is too large (the limit is about 1.8e308)");
    }
    syntax_error = true;
    // nlohmann: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax
    // error while parsing value - invalid literal; last read: 'tru,'": keep from "line".
    std::string what = e.what();
    const size_t at = what.find("line ");
    error = at == std::string::npos ? "unreadable" : what.substr(at);
    error_where = where();
    return false;
  }

 private:
  struct Level {
    json* value;
    std::string key;  // objects: the member being read
  };

  bool stop(const std::string& place, const std::string& problem) {
    error_where = place;
    error = problem;
    return false;
  }
  // The place of the value that comes next.
  std::string where() const {
    std::string w;
    for (size_t i = 0; i < levels_.size(); ++i) {
      const Level& l = levels_[i];
      const bool inside_child = i + 1 < levels_.size();  // then the child is already inserted
      if (l.value->is_array())
        w.append("[").append(std::to_string(l.value->size() - (inside_child ? 1 : 0))).append("]");
      else if (!l.key.empty()) {
        if (!w.empty()) w += '.';
        w += l.key;
      }
    }
    return w;
  }
  json* insert(json&& v) {
    if (levels_.empty()) {
      root = std::move(v);
      return &root;
    }
    Level& top = levels_.back();
    if (top.value->is_array()) {
      top.value->push_back(std::move(v));
      return &top.value->back();
    }
    json& slot = (*top.value)[top.key];
    slot = std::move(v);
    top.key.clear();
    return &slot;
  }
  bool put(json&& v) {
    insert(std::move(v));
    return true;
  }
  bool open(json&& container) {
    if (levels_.size() >= kMaxDepth)
      return stop(where(), "nested deeper than " + std::to_string(kMaxDepth) + " levels");
    const std::string key = levels_.empty() ? "" : levels_.back().key;
    json* at = insert(std::move(container));
    if (!levels_.empty() && levels_.back().value->is_object()) levels_.back().key = key;
    levels_.push_back({at, ""});
    return true;
  }
  bool close() {
    levels_.pop_back();
    if (!levels_.empty() && levels_.back().value->is_object()) levels_.back().key.clear();
    return true;
  }

  std::vector<Level> levels_;
};

std::string line_and_column(const std::string& text, size_t position) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < position && i < text.size(); ++i) {
    if (text[i] == '\n')
      ++line, column = 1;
    else
      ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::string plain_number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

}  // namespace

json parse_json(const std::string& text, const std::string& source) {
  PlacedBuilder builder;
  if (json::sax_parse(text, &builder, json::input_format_t::json, true, false))
    return std::move(builder.root);
  const std::string where = builder.error_where.empty() ? "" : builder.error_where + ": ";
  if (builder.syntax_error)
    throw InputError(source + ": " + where + "not valid JSON: " + builder.error);
  const std::string at =
      builder.error_position ? " (" + line_and_column(text, *builder.error_position) + ")" : "";
  throw InputError(source + ": " + where + builder.error + at);
}

json load_json_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status))
    throw InputError("cannot open " + what + " '" + path + "': no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError("cannot open " + what + " '" + path + "': not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open " + what + " '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError("cannot read " + what + " '" + path + "'");
  return parse_json(text.str(), path);
}

void JsonProblems::add(const std::string& where, const std::string& problem) {
  lines_.push_back(source_ + ": " + (where.empty() ? "" : where + ": ") + problem);
  if (mode_ == Mode::ThrowFirst) throw InputError(lines_.back());
}

void JsonProblems::throw_if_any() const {
  if (lines_.empty()) return;
  std::string all;
  for (size_t i = 0; i < lines_.size(); ++i) all += (i ? "\n" : "") + lines_[i];
  throw InputError(all);
}

JsonPlace::JsonPlace(const json& value, JsonProblems& problems, std::string where)
    : value_(&value), problems_(&problems), where_(std::move(where)) {}

static const json& absent_value() {
  static const json kNull;
  return kNull;
}

JsonPlace::JsonPlace(JsonProblems& problems, std::string where)
    : value_(&absent_value()), problems_(&problems), where_(std::move(where)), missing_(true) {}

void JsonPlace::fail(const std::string& problem) const {
  problems_->add(where_, problem);
}

std::string JsonPlace::child(const std::string& key) const {
  return where_.empty() ? key : where_ + "." + key;
}

bool JsonPlace::has(const std::string& key) const {
  return present() && value_->is_object() && value_->contains(key);
}

JsonPlace JsonPlace::member(const std::string& key) const {
  if (!has(key)) return JsonPlace(*problems_, child(key));
  return JsonPlace(value_->at(key), *problems_, child(key));
}

JsonPlace JsonPlace::required(const std::string& key) const {
  if (present() && value_->is_object() && !has(key)) problems_->add(child(key), "missing");
  return member(key);
}

JsonPlace JsonPlace::operator[](size_t index) const {
  const std::string w = where_ + "[" + std::to_string(index) + "]";
  if (!present() || !value_->is_array() || index >= value_->size()) return JsonPlace(*problems_, w);
  return JsonPlace((*value_)[index], *problems_, w);
}

std::vector<std::string> JsonPlace::keys() const {
  std::vector<std::string> out;
  if (present() && value_->is_object())
    for (auto it = value_->begin(); it != value_->end(); ++it) out.push_back(it.key());
  return out;
}

bool JsonPlace::object(std::initializer_list<const char*> allowed) const {
  return object(std::vector<std::string>(allowed.begin(), allowed.end()));
}

bool JsonPlace::object(const std::vector<std::string>& allowed) const {
  if (!present()) return false;
  if (!value_->is_object()) {
    fail("expected an object, got " + got());
    return false;
  }
  bool known = true;
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool ok = false;
    for (const auto& k : allowed) ok = ok || it.key() == k;
    if (!ok) problems_->add(child(it.key()), "unknown key (valid: " + join(allowed) + ")");
    known = known && ok;
  }
  return known;
}

std::optional<size_t> JsonPlace::array(size_t min, size_t max) const {
  if (!present()) return std::nullopt;
  const bool sized = value_->is_array() && value_->size() >= min && value_->size() <= max;
  if (sized) return value_->size();
  std::string want =
      "an array of " + std::to_string(min) + ".." + std::to_string(max) + " elements";
  if (max == std::numeric_limits<size_t>::max())
    want = min == 0   ? "an array"
           : min == 1 ? "a non-empty array"
                      : "an array of at least " + std::to_string(min) + " elements";
  else if (min == max)
    want = "an array of " + std::to_string(min) + " elements";
  std::string was = got();
  if (value_->is_array())
    was = value_->empty() ? "an empty array" : "an array of " + std::to_string(value_->size());
  fail("expected " + want + ", got " + was);
  return std::nullopt;
}

std::optional<std::string> JsonPlace::string() const {
  if (!present()) return std::nullopt;
  if (value_->is_string()) return value_->get<std::string>();
  fail("expected a string, got " + got());
  return std::nullopt;
}

std::optional<bool> JsonPlace::boolean() const {
  if (!present()) return std::nullopt;
  if (value_->is_boolean()) return value_->get<bool>();
  fail("expected true or false, got " + got());
  return std::nullopt;
}

std::optional<int64_t> JsonPlace::integer(int64_t lo, int64_t hi) const {
  if (!present()) return std::nullopt;
  const std::string want =
      "expected an integer " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + got();
  // Compared before any conversion: 1e20 or 2^64-1 is refused, never cast.
  if (value_->is_number_unsigned()) {
    const uint64_t v = value_->get<uint64_t>();
    if (hi >= 0 && v <= uint64_t(hi) && int64_t(v) >= lo) return int64_t(v);
  } else if (value_->is_number_integer()) {
    const int64_t v = value_->get<int64_t>();
    if (v >= lo && v <= hi) return v;
  } else if (value_->is_number_float()) {
    const double v = value_->get<double>();
    if (v == std::floor(v) && v >= double(lo) && v <= double(hi)) {
      // Near the ends of int64 a double may round past the bound.
      if (v < 9.2e18 && v > -9.2e18) return int64_t(v);
    }
  }
  fail(want);
  return std::nullopt;
}

std::optional<uint64_t> JsonPlace::unsigned_integer() const {
  if (!present()) return std::nullopt;
  if (value_->is_number_unsigned()) return value_->get<uint64_t>();
  if (value_->is_number_integer() && value_->get<int64_t>() >= 0)
    return uint64_t(value_->get<int64_t>());
  if (value_->is_number_float()) {
    const double v = value_->get<double>();
    if (v == std::floor(v) && v >= 0 && v < 1.8e19) return uint64_t(v);
  }
  fail("expected an integer 0..18446744073709551615, got " + got());
  return std::nullopt;
}

std::optional<double> JsonPlace::number(double lo, double hi) const {
  if (!present()) return std::nullopt;
  if (value_->is_number()) {
    const double v = value_->get<double>();
    if (std::isfinite(v) && v >= lo && v <= hi) return v;
  }
  const bool bounded =
      lo > -std::numeric_limits<double>::max() || hi < std::numeric_limits<double>::max();
  fail("expected a number" + (bounded ? " " + plain_number(lo) + ".." + plain_number(hi) : "") +
       ", got " + got());
  return std::nullopt;
}

namespace {

// A string as JSON text, for messages; a byte that is not UTF-8 becomes U+FFFD
// (the parser accepts only UTF-8, but a message must never throw).
std::string quoted(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

}  // namespace

std::string JsonPlace::got() const {
  if (missing_) return "nothing";
  const json& v = *value_;
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.size() <= 40) return quoted(s);
    size_t cut = 40;  // not inside a UTF-8 sequence: dump() throws on a cut one
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
    return quoted(s.substr(0, cut)) + "...";
  }
  return v.dump();  // numbers as written (3.5, 1e+20), true, false, null
}

}  // namespace lf
