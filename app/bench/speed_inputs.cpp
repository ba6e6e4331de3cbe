// The speed group's input files: the generated light field in every format
// lfview reads, so that decoding and peak memory are measured per format.
// PNG and TIFF through lfview's own writers; BMP, TGA and JPEG (quality 95)
// through stb_image_write (libstb-dev), compiled here for the bench alone.
#include <filesystem>
#include <stdexcept>

#include "bench/speed.hpp"
#include "lfview/image/image_io.hpp"
#include "lfview/render/disparity_io.hpp"
#include "lfview/util/format.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#endif
#include <stb/stb_image_write.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace lfapp::bench {

SpeedInputs write_speed_inputs(const lf::LightField& lf, const lf::DisparityMap& truth,
                               const std::string& dir) {
  std::filesystem::create_directories(dir);
  SpeedInputs in;
  in.dir = dir;
  in.mi = lf::fmt_num(lf.grid.spec().pitch_x);
  const lf::Image& im = lf.image;
  lf::save_image(in.path("png"), im);
  lf::save_image(in.path("tif"), im);
  in.formats = {"png", "tif"};
  if (im.bits() == 8) {  // stb_image_write takes 8-bit samples only
    const int w = im.width(), h = im.height(), c = im.channels();
    if (!stbi_write_bmp(in.path("bmp").c_str(), w, h, c, im.data8()) ||
        !stbi_write_tga(in.path("tga").c_str(), w, h, c, im.data8()) ||
        !stbi_write_jpg(in.path("jpg").c_str(), w, h, c, im.data8(), 95))
      throw std::runtime_error("bench: cannot write the speed inputs into " + dir);
    in.formats.insert(in.formats.end(), {"bmp", "tga", "jpg"});
  }
  lf::save_disparity_csv(in.kmap(), truth);
  return in;
}

}  // namespace lfapp::bench
