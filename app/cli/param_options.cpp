#include "cli/param_options.hpp"

#include <cstdio>

namespace lfapp {

void add_param_options(CLI::App* cmd, ParamOptions& o,
                       const std::function<bool(const lf::ParamDef&)>& want) {
  for (const lf::ParamDef& d : lf::param_table()) {
    if (want && !want(d)) continue;
    cmd->add_option("--" + d.name, o.given[d.name], d.help_line())->type_name(d.value_name);
  }
  for (const lf::OldSpelling& old : lf::old_spellings()) {
    const lf::ParamDef* d = lf::find_param(old.name);
    if (old.old_name.find('_') != std::string::npos || (want && !want(*d))) continue;
    cmd->add_option("--" + old.old_name, o.given[old.old_name])->group("");  // hidden
  }
}

std::vector<std::pair<std::string, std::string>> given_params(const ParamOptions& o) {
  std::vector<std::pair<std::string, std::string>> out;
  auto take = [&](const std::string& name) {
    auto it = o.given.find(name);
    if (it != o.given.end() && !it->second.empty()) out.push_back({name, it->second});
  };
  for (const lf::ParamDef& d : lf::param_table()) take(d.name);
  for (const lf::OldSpelling& old : lf::old_spellings()) take(old.old_name);
  return out;
}

void print_deprecation(const std::string& what, const lf::OldSpelling& old) {
  std::fprintf(stderr, "lfview: note: %s is %s\n", what.c_str(), old.note.c_str());
}

void apply_param_options(const ParamOptions& o, lf::RenderSettings& s) {
  std::vector<std::pair<std::string, const lf::OldSpelling*>>
      notes;  // after the checks: one line per error
  for (const auto& [name, text] : given_params(o)) {
    const lf::OldSpelling* old = nullptr;
    const lf::ParamDef* d = lf::find_param(name, &old);
    const std::string what = "--" + name;
    lf::require_applies(*d, s.algorithm, what);
    if (old) {
      notes.push_back({what, old});
      old->read(s, text, what);
    } else {
      d->read(s, text, what);
    }
  }
  for (const auto& [what, old] : notes) print_deprecation(what, *old);
}

}  // namespace lfapp
