// TLCT's calib.cfg, offset and four-corner layouts: docs/camera-format.md,
// "TLCT calib.cfg". "Key: value" lines as TLCT reads them; the fields are
// checked here, each error naming its key.
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "lfview/image/image_io.hpp"
#include "lfview/render/calibration_file.hpp"
#include "lfview/render/lattice.hpp"
#include "lfview/util/error.hpp"
#include "lfview/util/format.hpp"
#include "lfview/util/numbers.hpp"

namespace lf {
namespace {

std::string trim(const std::string& t) {
  const size_t a = t.find_first_not_of(" \t\r"), b = t.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : t.substr(a, b - a + 1);
}

class Fields {
 public:
  Fields(const std::string& text, const std::string& source) : source_(source) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      line = trim(line);
      if (line.empty() || line[0] == '#') continue;
      const size_t colon = line.find(':');
      if (colon == std::string::npos) continue;  // TLCT skips such lines too
      const std::string key = trim(line.substr(0, colon)), value = trim(line.substr(colon + 1));
      if (key.empty()) continue;
      auto [it, fresh] = map_.emplace(key, value);
      if (!fresh && it->second != value)
        throw InputError(source_ + ": " + key + ": given twice, '" + it->second + "' and '" +
                         value + "'");
    }
  }
  bool has(const char* key) const { return map_.count(key) != 0; }
  bool empty() const { return map_.empty(); }
  double number(const char* key, const NumberRange& range, const char* meaning) const {
    return parse_number(source_ + ": " + key, text(key, meaning), range);
  }
  long long integer(const char* key, long long lo, long long hi, const char* meaning) const {
    return parse_integer(source_ + ": " + key, text(key, meaning), lo, hi);
  }
  long long integer_or(const char* key, long long lo, long long hi, long long fallback) const {
    return has(key) ? integer(key, lo, hi, "") : fallback;
  }
  const std::string& source() const { return source_; }

 private:
  const std::string& text(const char* key, const char* meaning) const {
    auto it = map_.find(key);
    if (it == map_.end()) throw InputError(source_ + ": " + key + ": missing (" + meaning + ")");
    if (it->second.empty()) throw InputError(source_ + ": " + key + ": empty (" + meaning + ")");
    return it->second;
  }
  std::string source_;
  std::map<std::string, std::string> map_;
};

const char* const kCornerKeys[8] = {
    "LeftTopMICenterX",    "LeftTopMICenterY",    "RightTopMICenterX",    "RightTopMICenterY",
    "LeftBottomMICenterX", "LeftBottomMICenterY", "RightBottomMICenterX", "RightBottomMICenterY"};

PointD transposed(PointD p, bool yes) {
  return yes ? PointD{p.y, p.x} : p;
}

// The four-corner layout: pitch and rotation from the corner MIs' centres.
void corner_lattice(const Fields& f, double d, bool columns, Lattice& l) {
  const NumberRange pixels{-65535, 65535};
  PointD c[4];
  for (int k = 0; k < 4; ++k)
    c[k] = {f.number(kCornerKeys[2 * k], pixels, "a corner MI's centre x, pixels"),
            f.number(kCornerKeys[2 * k + 1], pixels, "a corner MI's centre y, pixels")};
  // Work with the staggered lines as rows: transpose, and the line's far end
  // is then the given left-bottom MI (TLCT does the same).
  PointD lt = transposed(c[0], columns), rt = transposed(c[1], columns),
         lb = transposed(c[2], columns), rb = transposed(c[3], columns);
  if (columns) std::swap(rt, lb);
  const char* along_key = columns ? "LeftBottomMICenterY" : "RightTopMICenterX";
  const char* across_key = columns ? "RightTopMICenterX" : "LeftBottomMICenterY";
  const PointD top{rt.x - lt.x, rt.y - lt.y};
  const long cols = std::lround(std::hypot(top.x, top.y) / d) + 1;
  if (cols < 2)
    throw InputError(f.source() + ": " + along_key +
                     ": the corner MIs of the first line must lie at least one MIDiameter apart");
  const PointD e{top.x / (cols - 1), top.y / (cols - 1)};
  const double px = std::hypot(e.x, e.y);
  const PointD side{lb.x - lt.x, lb.y - lt.y};
  const double along = (side.x * e.x + side.y * e.y) / px;   // along the lines
  const double across = (side.y * e.x - side.x * e.y) / px;  // down, across them
  const long rows = std::lround(across / (d * std::sqrt(3.0) / 2)) + 1;
  if (rows < 2)
    throw InputError(f.source() + ": " + across_key +
                     ": the last line's corner MIs must lie at least one line below the first");
  const double half_steps = 2 * along / px;
  if (std::fabs(half_steps - std::round(half_steps)) > 0.5)
    throw InputError(f.source() + ": " + across_key +
                     ": the last line's first MI is not on the lattice of the first line's "
                     "(it is " +
                     fmt_num(along) + " pixels along the line from it)");
  const PointD right{rb.x - rt.x, rb.y - rt.y};
  if (std::hypot(right.x - side.x, right.y - side.y) > d / 4)
    throw InputError(f.source() + ": " +
                     std::string(columns ? "RightBottomMICenterY" : "RightBottomMICenterX") +
                     ": contradicts the other three corners (they make a parallelogram; this "
                     "corner is " +
                     fmt_num(std::hypot(right.x - side.x, right.y - side.y)) + " pixels off it)");
  const double py = across / (rows - 1);
  const double theta = std::atan2(e.y, e.x) * 180 / std::numbers::pi;
  // Back in the image's frame: a transposed lattice turns the other way.
  l.pitch_x = columns ? py : px;
  l.pitch_y = columns ? px : py;
  l.rotation = columns ? -theta : theta;
  l.centre = c[0];  // TLCT's MI (0, 0), where its lens-type pattern starts
}

// The offset layout: the central MI from the image centre, no rotation.
void offset_lattice(const Fields& f, double d, bool columns, int width, int height, Lattice& l) {
  const NumberRange pixels{-65535, 65535};
  const double x = f.number("CentralMIOffsetX", pixels, "the central MI's x offset, pixels right");
  const double y = f.number("CentralMIOffsetY", pixels, "the central MI's y offset, pixels up");
  regular_hex_pitch(columns ? Stagger::Columns : Stagger::Rows, d, l.pitch_x, l.pitch_y);
  // TLCT's formula (OpenCV coordinates, y up in the file).
  const PointD centre{width / 2.0 + x, height / 2.0 - y};
  // TLCT's MI (0, 0), where its lens-type pattern starts: the first line
  // whose centre is at least half a line spacing in, and its first MI whose
  // centre is at least half a diameter in.
  const PointD c = transposed(centre, columns);
  const double line = d * std::sqrt(3.0) / 2;
  const long up = long(std::floor((c.y - line / 2) / line));
  double x0 = c.x + (up % 2 != 0 ? d / 2 : 0);
  x0 -= std::floor((x0 - d / 2) / d) * d;
  l.centre = transposed(PointD{x0, c.y - up * line}, columns);
  l.rotation = 0;
}

}  // namespace

Camera read_tlct_cfg(const std::string& text, const std::string& source,
                     const ImageSizeSource& image_size) {
  const Fields f(text, source);
  if (f.empty() || !f.has("MIDiameter"))
    throw InputError(source +
                     ": not a camera file lfview reads: an lfview camera file (JSON, "
                     "docs/camera-format.md), a Raytrix XML calibration (<RayCalibData>) or a "
                     "TLCT calib.cfg (Key: value lines with MIDiameter)");
  const int width = int(f.integer("LensletWidth", 1, 65535, "the lenslet image width, pixels"));
  const int height = int(f.integer("LensletHeight", 1, 65535, "the lenslet image height, pixels"));
  // No larger than an image lfview opens (its default --max-pixels).
  const uint64_t most = LoadOptions{}.max_pixels;
  if (uint64_t(width) * uint64_t(height) > most)
    throw InputError(source + ": LensletWidth x LensletHeight " + std::to_string(width) + "x" +
                     std::to_string(height) + ": more than the " + std::to_string(most) +
                     " pixels of the largest image lfview opens");
  if (image_size) {
    const ImageSize im = image_size();
    if (im.width != width || im.height != height)
      throw InputError(source + ": " + (im.width != width ? "LensletWidth " : "LensletHeight ") +
                       std::to_string(im.width != width ? width : height) +
                       ": contradicts the image, which is " + std::to_string(im.width) + "x" +
                       std::to_string(im.height));
  }
  const double d = f.number("MIDiameter", NumberRange{1, 65535}, "the MI diameter, pixels");
  const bool columns = f.integer_or("MLADirection", 0, 1, 0) == 1;
  Lattice l;
  l.layout = GridLayout::Hexagonal;
  l.stagger = columns ? Stagger::Columns : Stagger::Rows;
  l.flip = f.integer_or("IsKepler", 0, 1, 1) == 1;  // TLCT's default: Keplerian
  const bool multi = f.integer_or("IsMultiFocus", 0, 1, 0) == 1;
  if (f.has("NearFocalLenType")) {
    const long long near = f.integer("NearFocalLenType", -1, 2, "");
    if (near >= 0 && !multi)
      throw InputError(source +
                       ": NearFocalLenType: names a lens type, but IsMultiFocus is not 1 (a "
                       "single-focus array has no lens types)");
  }
  l.lens_types = multi ? 3 : 1;
  bool corners = false;
  for (const char* key : kCornerKeys) corners = corners || f.has(key);
  if (corners && (f.has("CentralMIOffsetX") || f.has("CentralMIOffsetY")))
    throw InputError(source +
                     ": CentralMIOffsetX: contradicts the corner MIs (LeftTopMICenterX..): a "
                     "calib.cfg has the offset layout or the four-corner layout, not both");
  if (corners)
    corner_lattice(f, d, columns, l);
  else if (f.has("CentralMIOffsetX") || f.has("CentralMIOffsetY"))
    offset_lattice(f, d, columns, width, height, l);
  else
    throw InputError(source +
                     ": CentralMIOffsetX: missing: the offset layout needs CentralMIOffsetX/Y, "
                     "the four-corner layout LeftTopMICenterX/Y .. RightBottomMICenterX/Y");
  return lattice_camera(l, width, height, source);
}

}  // namespace lf
