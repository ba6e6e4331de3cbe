#include "lfview/algorithms.hpp"

#include <algorithm>

#include "lfview/error.hpp"
#include "lfview/reference.hpp"

namespace lf {

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = {"av", "ssp", "sspb", "dm", "db"};
  return names;
}

std::string algorithm_name(Algorithm a) { return algorithm_names()[int(a)]; }

Algorithm parse_algorithm(const std::string& name) {
  const auto& names = algorithm_names();
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw InputError("--algo " + name + ": unknown algorithm; valid: av, ssp, sspb, dm, db");
  return Algorithm(it - names.begin());
}

int default_patch(const LensletGrid& grid) {
  return std::max(1, floor_to_odd(std::min(grid.mi_width(), grid.mi_height()) / 5.0));
}

ImageF render(const LightField& lf, const RenderSettings& s, Implementation impl) {
  const bool ref = impl == Implementation::Reference;
  const int patch = s.patch > 0 ? s.patch : default_patch(lf.grid);
  switch (s.algorithm) {
    case Algorithm::AV: {
      AvParams p{s.view};
      return ref ? reference::render_av(lf, p) : render_av(lf, p);
    }
    case Algorithm::SSP: {
      SspParams p{s.view, patch};
      return ref ? reference::render_ssp(lf, p) : render_ssp(lf, p);
    }
    case Algorithm::SSPB: {
      SspbParams p{s.view, patch, s.window, s.sigma_x, s.sigma_y};
      return ref ? reference::render_sspb(lf, p) : render_sspb(lf, p);
    }
    case Algorithm::DM:
    case Algorithm::DB:
      break;
  }
  throw InputError("--algo " + algorithm_name(s.algorithm) + ": not implemented yet");
}

}  // namespace lf
