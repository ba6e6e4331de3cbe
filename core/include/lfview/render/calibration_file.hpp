#pragma once
// Camera files of every kind `--camera FILE` accepts, told apart by their
// content: lfview's own JSON (docs/camera-format.md), Raytrix XML
// calibrations (RayCalibData) and TLCT's calib.cfg, in its offset and its
// four-corner layout. Each reader gives lfview's camera or one InputError
// naming the file and the field that is wrong, missing or contradictory.
#include <functional>
#include <string>

#include "lfview/render/camera.hpp"

namespace lf {

enum class CameraFileKind { Lfview, RaytrixXml, TlctCfg };
// By content: '{' starts lfview's JSON, '<' an XML calibration, anything
// else a TLCT cfg (key: value lines). Leading white space and a UTF-8 BOM
// are skipped.
CameraFileKind camera_file_kind(const std::string& text);
const char* camera_file_kind_name(CameraFileKind kind);

// The size of the image the camera belongs to. Raytrix's offset is measured
// from the image centre, so its reader needs it; TLCT's cfg states its own,
// which must match.
struct ImageSize {
  int width = 0, height = 0;
};
using ImageSizeSource = std::function<ImageSize()>;

// Reads a camera file of any kind. `image_size` is called only when the file
// needs the image's size (Raytrix) or states one to check (TLCT); it may be
// empty when no image is known (then those files are an error).
Camera load_any_camera_file(const std::string& path, const ImageSizeSource& image_size);
Camera read_camera_text(const std::string& text, const std::string& source,
                        const ImageSizeSource& image_size);

// The two importers (the text of the file; `source` names it in messages).
Camera read_raytrix_xml(const std::string& text, const std::string& source, ImageSize image);
Camera read_tlct_cfg(const std::string& text, const std::string& source,
                     const ImageSizeSource& image_size);

}  // namespace lf
