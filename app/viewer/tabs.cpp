#include "viewer/tabs.hpp"

#include "lfview/util/error.hpp"

namespace lfapp {
namespace {

constexpr const char* kLabels[kTabCount] = {"Light field", "AV", "SSP",  "SSPB",
                                            "DM",          "DB", "Depth"};
constexpr const char* kKeys[kTabCount] = {"lightfield", "av", "ssp", "sspb", "dm", "db", "depth"};

}  // namespace

const char* tab_label(Tab t) {
  return kLabels[int(t)];
}
const char* tab_key(Tab t) {
  return kKeys[int(t)];
}

Tab parse_tab(const std::string& key) {
  for (int i = 0; i < kTabCount; ++i)
    if (key == kKeys[i]) return Tab(i);
  throw lf::InputError("--tab " + key +
                       ": unknown tab; valid: lightfield, av, ssp, sspb, dm, db, depth");
}

lf::Algorithm tab_algorithm(Tab t) {
  switch (t) {
    case Tab::AV:
      return lf::Algorithm::AV;
    case Tab::SSP:
      return lf::Algorithm::SSP;
    case Tab::DM:
    case Tab::Depth:
      return lf::Algorithm::DM;
    case Tab::DB:
      return lf::Algorithm::DB;
    case Tab::LightField:
    case Tab::SSPB:
      break;
  }
  return lf::Algorithm::SSPB;
}

std::vector<const lf::ParamDef*> tab_params(Tab t) {
  std::vector<const lf::ParamDef*> out;
  if (!renders_image(t)) return out;
  for (const lf::ParamDef& d : lf::param_table())
    if (d.viewer && d.applies_to(tab_algorithm(t)) && (t != Tab::Depth || d.estimator))
      out.push_back(&d);
  return out;
}

}  // namespace lfapp
