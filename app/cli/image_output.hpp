#pragma once
// What every command that writes an image shares: --png-level, and where its
// status line goes when the image itself goes to standard output (-o -).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

namespace lfapp {

// Adds --png-level N (0..12, libdeflate's level) to `cmd`.
void add_png_level_option(CLI::App* cmd, int& level);

// The text that -o's help gives for an image output.
extern const char* const kImageOutputHelp;

// stderr when `output` is "-" (the PNG's bytes own stdout), stdout otherwise.
FILE* status_stream(const std::string& output);

}  // namespace lfapp
