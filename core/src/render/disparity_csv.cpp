// Disparity maps as CSV text (spec section 5 output; `--kmap` input).
#include <charconv>
#include <fstream>
#include <sstream>
#include <vector>

#include "lfview/image/image_io.hpp"
#include "lfview/render/disparity_io.hpp"
#include "lfview/util/error.hpp"

namespace lf {
namespace {

constexpr int kLargestK = 1 << 20;  // far beyond any micro image; keeps sums in int

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

std::string disparity_csv(const DisparityMap& map) {
  std::string text;
  for (int i = 0; i < map.rows; ++i) {
    for (int j = 0; j < map.cols; ++j) {
      if (j) text += ',';
      text += std::to_string(map.at(i, j));
    }
    text += '\n';
  }
  return text;
}

DisparityMap parse_disparity_csv(const std::string& text, const std::string& name) {
  std::vector<std::string> lines;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();
  if (lines.empty())
    throw InputError("'" + name +
                     "' holds no disparity map: expected one line of comma-separated integers per "
                     "micro-image row");
  DisparityMap map;
  map.rows = int(lines.size());
  for (size_t l = 0; l < lines.size(); ++l) {
    const std::string where = "'" + name + "' line " + std::to_string(l + 1);
    int fields = 0;
    std::stringstream row(lines[l]);
    for (std::string field; std::getline(row, field, ',');) {
      ++fields;
      const std::string f = trim(field);
      int value = -1;
      auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
      if (f.empty() || ec != std::errc() || end != f.data() + f.size() || value < 0 ||
          value > kLargestK)
        throw InputError(where + ", value " + std::to_string(fields) + ": '" + f +
                         "' is not an integer 0.." + std::to_string(kLargestK));
      map.k.push_back(value);
    }
    if (!lines[l].empty() && lines[l].back() == ',')
      throw InputError(where + " ends with a comma: expected integers separated by commas");
    if (l == 0) map.cols = fields;
    if (fields != map.cols)
      throw InputError(where + " has " + std::to_string(fields) + " values but line 1 has " +
                       std::to_string(map.cols) + ": every row of the map needs the same count");
  }
  return map;
}

void save_disparity_csv(const std::string& path, const DisparityMap& map) {
  save_text_atomically(path, disparity_csv(map));
}

DisparityMap load_disparity_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("--kmap '" + path + "': cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_disparity_csv(ss.str(), path);
}

}  // namespace lf
