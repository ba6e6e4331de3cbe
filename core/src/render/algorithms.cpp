#include "lfview/render/algorithms.hpp"

#include <algorithm>

#include "lfview/render/disparity_cache.hpp"
#include "lfview/render/reference.hpp"
#include "lfview/util/error.hpp"
#include "render/general_grid.hpp"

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
      resolve(grid, s.region);  // before estimating, and before any progress line
      if (s.subpixel)
        require_subpixel_map(s.disparity ? s.disparity->subpixel.size() == s.disparity->k.size()
                                         : s.method == DisparityMethod::Robust);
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

namespace {

// The settings every renderer sees: the camera's flip (the same for every
// algorithm) and the default patch where none is given.
RenderSettings effective(const LightField& lf, RenderSettings s) {
  s.view.flip = lf.flip;
  if (s.patch <= 0) s.patch = default_patch(lf.grid);
  return s;
}

DmParams dm_params(const RenderSettings& s) {
  return DmParams{s.view, s.subpixel, s.region};
}

DbParams db_params(const RenderSettings& s) {
  DbParams p{s.view, s.wsp, s.sigma_x, s.sigma_y, s.subpixel, s.region};
  validate(p);  // a bad WSP or sigma fails before estimating
  return p;
}

}  // namespace

ImageF render(const LightField& lf, const RenderSettings& settings, Implementation impl) {
  const RenderSettings s = effective(lf, settings);
  const bool ref = impl == Implementation::Reference;
  switch (s.algorithm) {
    case Algorithm::AV: {
      AvParams p{s.view};
      return ref ? reference::render_av(lf, p) : render_av(lf, p);
    }
    case Algorithm::SSP: {
      SspParams p{s.view, s.patch};
      return ref ? reference::render_ssp(lf, p) : render_ssp(lf, p);
    }
    case Algorithm::SSPB: {
      SspbParams p{s.view, s.patch, s.window, s.sigma_x, s.sigma_y};
      return ref ? reference::render_sspb(lf, p) : render_sspb(lf, p);
    }
    case Algorithm::DM: {
      const DmParams p = dm_params(s);
      const auto k = disparity_for(lf, s, impl);
      return ref ? reference::render_dm(lf, *k, p) : render_dm(lf, *k, p);
    }
    case Algorithm::DB: {
      const DbParams p = db_params(s);
      const auto k = disparity_for(lf, s, impl);
      return ref ? reference::render_db(lf, *k, p) : render_db(lf, *k, p);
    }
  }
  throw InputError("--algo " + algorithm_name(s.algorithm) + ": unknown algorithm");
}

RenderSize render_size(const LightField& lf, const RenderSettings& settings) {
  const RenderSettings s = effective(lf, settings);
  const LensletGrid& g = lf.grid;
  switch (s.algorithm) {
    case Algorithm::AV:
      return {g.cols(), g.rows()};
    case Algorithm::SSP:
    case Algorithm::SSPB:
      return general::output_size(g, s.patch);
    case Algorithm::DM:
      return general::output_size(g, dm_layout(g, *disparity_for(lf, s), dm_params(s)).M, s.region);
    case Algorithm::DB: {
      const DbParams p = db_params(s);
      return general::output_size(g, db_layout(g, *disparity_for(lf, s), p).M, s.region);
    }
  }
  throw InputError("--algo " + algorithm_name(s.algorithm) + ": unknown algorithm");
}

void render_into(const LightField& lf, const RenderSettings& settings, const RenderTarget& target) {
  const RenderSettings s = effective(lf, settings);
  switch (s.algorithm) {
    case Algorithm::AV:
      return render_av(lf, AvParams{s.view}, target);
    case Algorithm::SSP:
      return render_ssp(lf, SspParams{s.view, s.patch}, target);
    case Algorithm::SSPB:
      return render_sspb(lf, SspbParams{s.view, s.patch, s.window, s.sigma_x, s.sigma_y}, target);
    case Algorithm::DM:
      return render_dm(lf, *disparity_for(lf, s), dm_params(s), target);
    case Algorithm::DB: {
      const DbParams p = db_params(s);
      return render_db(lf, *disparity_for(lf, s), p, target);
    }
  }
  throw InputError("--algo " + algorithm_name(s.algorithm) + ": unknown algorithm");
}

Image render_image(const LightField& lf, const RenderSettings& s, int bits) {
  const RenderSize size = render_size(lf, s);
  Image out = Image::uninitialized(size.width, size.height, lf.image.channels(), bits);
  render_into(lf, s, target_of(out));
  return out;
}

}  // namespace lf
