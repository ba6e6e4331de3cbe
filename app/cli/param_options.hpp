#pragma once
// Command-line options generated from the parameter table
// (lfview/render/param_table.hpp): one --NAME per row, its help and default
// from the table, the old spellings still accepted with a note.
#include <CLI/CLI.hpp>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "lfview/render/param_table.hpp"

namespace lfapp {

struct ParamOptions {
  std::map<std::string, std::string> given;  // option name -> text as typed (map: stable storage)
};

// Adds --NAME for each row `want` accepts (all rows when empty), and the old spellings of those.
void add_param_options(CLI::App* cmd, ParamOptions& o,
                       const std::function<bool(const lf::ParamDef&)>& want = {});

// The given options in table order, then the old spellings, as (name, text).
std::vector<std::pair<std::string, std::string>> given_params(const ParamOptions& o);

// Stores the given options in `s`: each must apply to s.algorithm (else an
// error naming the algorithms it applies to); old spellings print a note.
void apply_param_options(const ParamOptions& o, lf::RenderSettings& s);

// "lfview: note: --sigma-x is deprecated: use sigma SX,SY" on stderr.
void print_deprecation(const std::string& what, const lf::OldSpelling& old);

}  // namespace lfapp
