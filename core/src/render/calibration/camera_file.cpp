// Any camera file, by content (lfview/render/calibration_file.hpp).
#include <fstream>
#include <sstream>

#include "lfview/render/calibration_file.hpp"
#include "lfview/util/error.hpp"

namespace lf {
namespace {

constexpr size_t kMaxCameraFile = size_t(1) << 22;  // calibration files are a few KiB

size_t content_start(const std::string& text) {
  size_t k = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (k < text.size() &&
         (text[k] == ' ' || text[k] == '\t' || text[k] == '\r' || text[k] == '\n'))
    ++k;
  return k;
}

}  // namespace

CameraFileKind camera_file_kind(const std::string& text) {
  const size_t k = content_start(text);
  if (k < text.size() && text[k] == '{') return CameraFileKind::Lfview;
  if (k < text.size() && text[k] == '<') return CameraFileKind::RaytrixXml;
  return CameraFileKind::TlctCfg;
}

const char* camera_file_kind_name(CameraFileKind kind) {
  switch (kind) {
    case CameraFileKind::Lfview:
      return "lfview camera file";
    case CameraFileKind::RaytrixXml:
      return "Raytrix XML calibration";
    case CameraFileKind::TlctCfg:
      return "TLCT calib.cfg";
  }
  return "camera file";
}

Camera read_camera_text(const std::string& text, const std::string& source,
                        const ImageSizeSource& image_size) {
  switch (camera_file_kind(text)) {
    case CameraFileKind::Lfview:
      return parse_camera_file(text, source);
    case CameraFileKind::RaytrixXml:
      if (!image_size)
        throw InputError(source +
                         ": a Raytrix calibration measures its offset from the image centre; "
                         "open it with its image");
      return read_raytrix_xml(text, source, image_size());
    case CameraFileKind::TlctCfg:
      return read_tlct_cfg(text, source, image_size);
  }
  throw InputError(source + ": unknown camera file");
}

Camera load_any_camera_file(const std::string& path, const ImageSizeSource& image_size) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("camera file '" + path + "': cannot read it");
  std::string text(kMaxCameraFile + 1, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(size_t(in.gcount()));
  if (text.size() > kMaxCameraFile)
    throw InputError("camera file '" + path + "': larger than 4 MiB; not a camera file");
  // The path starts every message, as the JSON reader's do ("PATH: KEY: problem").
  return read_camera_text(text, path, image_size);
}

}  // namespace lf
