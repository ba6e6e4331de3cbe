#include "lfview/render/algorithms.hpp"

#include <algorithm>

#include "lfview/render/disparity_cache.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/util/error.hpp"

namespace lf {

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names = {"av", "ssp", "sspb", "dm", "db"};
  return names;
}

std::string algorithm_name(Algorithm a) {
  return algorithm_names()[int(a)];
}

Algorithm parse_algorithm(const std::string& name) {
  const auto& names = algorithm_names();
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    throw InputError("--algo " + name + ": unknown algorithm; valid: av, ssp, sspb, dm, db");
  return Algorithm(it - names.begin());
}

int default_patch(const LensletGrid& grid) {
  return std::max(1, floor_to_odd(std::min(grid.mi_width(), grid.mi_height()) / 5.0));
}

DisparityParams disparity_params(const RenderSettings& s) {
  DisparityParams p;
  p.view = s.view;
  p.block = s.block;
  p.alpha = s.alpha;
  p.max_disparity = s.max_disparity;
  p.method = s.method;
  return p;
}

std::shared_ptr<const DisparityMap> disparity_for(const LightField& lf, const RenderSettings& s,
                                                  Implementation impl, const EstimateHooks& hooks) {
  if (s.disparity) return s.disparity;
  return shared_disparity_cache().get(lf, disparity_params(s), impl == Implementation::Reference,
                                      hooks);
}

void validate_settings(const LensletGrid& grid, const RenderSettings& s) {
  switch (s.algorithm) {
    case Algorithm::AV:
      validate(grid, AvParams{s.view});
      return;
    case Algorithm::SSP:
      validate(grid, SspParams{s.view, s.patch ? s.patch : default_patch(grid)});
      return;
    case Algorithm::SSPB:
      resolve(grid, SspbParams{s.view, s.patch ? s.patch : default_patch(grid), s.window, s.sigma_x,
                               s.sigma_y});
      return;
    case Algorithm::DM:
    case Algorithm::DB: {
      const DbParams db{s.view, s.wsp, s.sigma_x, s.sigma_y};
      if (s.algorithm == Algorithm::DB) validate(db);
      if (!s.disparity) {
        resolve(grid, disparity_params(s));  // the estimator's checks
      } else if (s.algorithm == Algorithm::DM) {
        dm_layout(grid, *s.disparity, DmParams{s.view});  // a given map's patches must fit
      } else {
        db_layout(grid, *s.disparity, db);
      }
      return;
    }
  }
}

ImageF render(const LightField& lf, const RenderSettings& s, Implementation impl,
              const EstimateHooks& hooks) {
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
    case Algorithm::DM: {
      DmParams p{s.view};
      const auto k = disparity_for(lf, s, impl, hooks);
      return ref ? reference::render_dm(lf, *k, p) : render_dm(lf, *k, p);
    }
    case Algorithm::DB: {
      DbParams p{s.view, s.wsp, s.sigma_x, s.sigma_y};
      validate(p);  // a bad WSP or sigma fails before estimating
      const auto k = disparity_for(lf, s, impl, hooks);
      return ref ? reference::render_db(lf, *k, p) : render_db(lf, *k, p);
    }
  }
  throw InputError("--algo " + algorithm_name(s.algorithm) + ": unknown algorithm");
}

}  // namespace lf
