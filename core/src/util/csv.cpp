#include "lfview/util/csv.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "lfview/util/error.hpp"

namespace lf {
namespace {
constexpr const char* kUnterminated = "unterminated quoted field";
}  // namespace

std::vector<CsvRecord> parse_csv(std::string_view text, bool* complete_last_line) {
  std::vector<CsvRecord> out;
  if (complete_last_line) *complete_last_line = text.empty() || text.back() == '\n';
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  size_t i = 0;
  int line = 1;
  while (i < text.size()) {
    CsvRecord rec;
    rec.line = line;
    std::string field;
    bool in_record = true, any = false;
    while (in_record) {
      if (i >= text.size()) break;
      char c = text[i];
      if (c == '"' && field.empty()) {
        // Quoted field: runs to the closing quote that is not doubled.
        ++i;
        bool closed = false;
        while (i < text.size()) {
          c = text[i++];
          if (c == '"') {
            if (i < text.size() && text[i] == '"') {
              field += '"';
              ++i;
            } else {
              closed = true;
              break;
            }
          } else {
            if (c == '\n') ++line;
            field += c;
          }
        }
        any = true;
        if (!closed) {
          rec.error = kUnterminated;
          in_record = false;
          break;
        }
        // Only a separator or the end of the line may follow.
        if (i < text.size() && text[i] != ',' && text[i] != '\n' && text[i] != '\r') {
          rec.error = "text after a closing quote";
          while (i < text.size() && text[i] != '\n') ++i;
        }
        continue;
      }
      if (c == ',') {
        rec.fields.push_back(std::move(field));
        field.clear();
        any = true;
        ++i;
      } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
        i += 2;
        ++line;
        in_record = false;
      } else if (c == '\n') {
        ++i;
        ++line;
        in_record = false;
      } else {
        field += c;
        any = true;
        ++i;
      }
    }
    if (!any && field.empty() && rec.error.empty()) continue;  // blank line
    rec.fields.push_back(std::move(field));
    out.push_back(std::move(rec));
  }
  return out;
}

std::vector<CsvRecord> parse_csv(std::string_view text, const std::string& source,
                                 bool* complete_last_line) {
  std::vector<CsvRecord> records = parse_csv(text, complete_last_line);
  for (const CsvRecord& r : records) {
    if (r.error.empty()) continue;
    const std::string why = r.error == kUnterminated ? "a quoted field is never closed" : r.error;
    throw InputError(source + ":" + std::to_string(r.line) + ": " + why);
  }
  return records;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path + "': " + std::strerror(errno));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError("cannot read '" + path + "': read error");
  return ss.str();
}

std::string csv_field(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace lf
