#include "cli/image_output.hpp"

#include "cli/number_options.hpp"
#include "lfview/image/image_io.hpp"

namespace lfapp {

const char* const kImageOutputHelp =
    "the format follows the extension: .png, .tif or .tiff; - writes a PNG to standard output";

void add_png_level_option(CLI::App* cmd, int& level) {
  integer_in(cmd->add_option(
                 "--png-level", level,
                 "Compression level of PNG and TIFF output, 0 (stored) to 12 (smallest, slowest). "
                 "Default " +
                     std::to_string(lf::kDefaultPngLevel) + ", fast."),
             0, 12)
      ->type_name("0..12");
}

FILE* status_stream(const std::string& output) {
  return output == "-" ? stderr : stdout;
}

}  // namespace lfapp
