#pragma once
// Stimuli as they go on screen: 8-bit RGBA at their display size, and where
// the two images of a pair sit (spec voting.md "Presentation").
#include "lfview/image/image.hpp"

namespace lf {

// Any stored image (1-4 channels, 8 or 16 bits) as 8-bit RGBA.
Image to_rgba8(const Image& image);
// Resamples an 8-bit RGBA image in linear light (stb_image_resize; Mitchell
// when shrinking, Catmull-Rom when enlarging). The same size returns a copy.
Image resize_rgba8(const Image& rgba, int width, int height);

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

struct PairLayout {
  int height = 0;  // the common display height
  PixelRect left, right;
};

// Both images side by side, each centred in its half of a screen_w x
// screen_h screen, scaled to a common height of at most max_height that fits
// above the bottom `panel_height` pixels with `margin` pixels above and below,
// and inside its half (aspect ratios kept). A half is (screen_w - gap) / 2
// wide, so at least `gap` pixels of background separate the images.
PairLayout layout_pair(int screen_w, int screen_h, int max_height, int panel_height, int margin,
                       int left_w, int left_h, int right_w, int right_h, int gap = 0);

}  // namespace lf
