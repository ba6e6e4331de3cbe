#include "analyze/table.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>

#include "lfview/util/csv.hpp"

namespace lfapp::report {
std::string format_number(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string test_prefix(int test) {
  return "t" + std::to_string(test + 1) + "-";
}

namespace {

std::string full(double v) {
  return std::isfinite(v) ? format_number("%.10g", v) : "";
}

std::string md_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    if (c == '\n') {
      out += ' ';
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

std::string not_available_text(int needed, const char* who) {
  return "n/a (needs at least " + std::to_string(needed) + " " + who + ")";
}

Cell not_available(int needed, const char* who) {
  const std::string t = not_available_text(needed, who);
  return {t, t};
}

Cell text(const std::string& s) {
  return {s, s};
}

Cell number(double v, int decimals, bool sign) {
  if (!std::isfinite(v)) return {"", ""};
  const std::string fmt =
      std::string("%") + (sign ? "+" : "") + "." + std::to_string(decimals) + "f";
  std::string md = format_number(fmt.c_str(), v);
  if (md == "+0." + std::string(decimals, '0') || md == "-0." + std::string(decimals, '0'))
    md = md.substr(1);  // no sign on a rounded zero
  return {md, full(v)};
}

Cell percent(double v) {
  if (!std::isfinite(v)) return missing("Inconclusive");
  return {format_number("%.2f %%", v), full(v)};
}

Cell count(double v) {
  const bool whole = std::abs(v - std::round(v)) < 1e-9;
  return {whole ? format_number("%.0f", v) : format_number("%.1f", v), full(v)};
}

Cell missing(const std::string& md) {
  return {md, ""};
}

std::string to_markdown(const Table& t) {
  std::string s;
  if (!t.title.empty()) s += "*" + md_escape(t.title) + "*\n\n";
  s += "|";
  for (const auto& h : t.header) s += " " + md_escape(h) + " |";
  s += "\n|";
  for (size_t i = 0; i < t.header.size(); ++i) s += i == 0 ? " --- |" : " ---: |";
  s += "\n";
  for (const auto& row : t.rows) {
    s += "|";
    for (size_t i = 0; i < t.header.size(); ++i)
      s += " " + md_escape(i < row.size() ? row[i].md : "") + " |";
    s += "\n";
  }
  return s + "\n";
}

std::string to_csv(const Table& t) {
  std::string s;
  for (size_t i = 0; i < t.header.size(); ++i) s += (i ? "," : "") + lf::csv_field(t.header[i]);
  s += "\n";
  for (const auto& row : t.rows) {
    for (size_t i = 0; i < t.header.size(); ++i)
      s += (i ? "," : "") + lf::csv_field(i < row.size() ? row[i].csv : "");
    s += "\n";
  }
  return s;
}

std::string slug(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c))
      out += static_cast<char>(std::tolower(c));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "x" : out;
}

}  // namespace lfapp::report
