#pragma once
// Disparity maps as files and pictures: the CSV of `lfview depth -o K.csv`
// (one line per MI row, comma-separated integers) that `--kmap` reads back,
// a colour-mapped picture with a legend of patch sizes, and raw 16-bit gray.
#include <string>

#include "lfview/image/image.hpp"
#include "lfview/render/disparity.hpp"

namespace lf {

std::string disparity_csv(const DisparityMap& map);
// Parses the CSV; `name` (the file) appears in errors, which say the line,
// the field and what is valid. Throws InputError.
DisparityMap parse_disparity_csv(const std::string& text, const std::string& name);

void save_disparity_csv(const std::string& path, const DisparityMap& map);  // atomic
DisparityMap load_disparity_csv(const std::string& path);

// The map drawn with a colour map (dark = small K, far; bright = large K,
// near), each MI a square cell, and a legend of the patch sizes beside it.
Image disparity_picture(const DisparityMap& map);
// One pixel per MI, 16-bit gray, the value K itself.
Image disparity_raw_image(const DisparityMap& map);

// Colour of t in [0, 1] on the picture's colour map, channels in [0, 1].
void disparity_colour(double t, double rgb[3]);

}  // namespace lf
