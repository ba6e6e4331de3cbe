// The parameter table is the one definition of every rendering parameter:
// each row is complete, and every place that takes parameters (plan keys,
// the viewer's controls, the CLI options, sidecars) takes exactly the table's
// rows, so adding a parameter in one place and forgetting another fails here.
#include <doctest/doctest.h>

#include <set>

#include "lfview/render/param_ranges.hpp"
#include "lfview/render/param_table.hpp"
#include "lfview/study/plan.hpp"
#include "lfview/synth/demo.hpp"
#include "lfview/util/error.hpp"
#include "viewer/tabs.hpp"

namespace {

const std::vector<lf::Algorithm> kAll = {lf::Algorithm::AV, lf::Algorithm::SSP, lf::Algorithm::SSPB,
                                         lf::Algorithm::DM, lf::Algorithm::DB};

// A plan of one "against" test whose image a sets `key` to `value`.
lf::Plan plan_with(lf::Algorithm a, const std::string& key, const nlohmann::json& value) {
  nlohmann::json image = {{"content", "d"}, {"algorithm", lf::algorithm_name(a)}};
  if (!key.empty()) image[key] = value;
  nlohmann::json b = {{"content", "d"}, {"algorithm", lf::algorithm_name(a)}};
  const nlohmann::json plan = {
      {"lfview_plan", 1},
      {"name", "t"},
      {"contents", {{"d", {{"demo", {{"mi", 15}, {"rows", 4}, {"cols", 5}}}}}}},
      {"tests",
       {{{"id", "x"},
         {"rule", "against"},
         {"a", image},
         {"b", b},
         {"cases", {{{"content", "d"}}}}}}}};
  return lf::parse_plan(plan, "p.json", ".");
}

std::string plan_error(lf::Algorithm a, const std::string& key, const nlohmann::json& value) {
  try {
    plan_with(a, key, value);
  } catch (const lf::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("param table: every row is complete, with one name and one key") {
  std::set<std::string> names, keys;
  const lf::LensletGrid grid = lf::make_demo_light_field().grid;
  for (const lf::ParamDef& d : lf::param_table()) {
    CAPTURE(d.name);
    CHECK(names.insert(d.name).second);
    CHECK(keys.insert(d.json_key).second);
    CHECK_FALSE(d.algorithms.empty());
    CHECK_FALSE(d.help.empty());
    CHECK_FALSE(d.default_text.empty());
    CHECK_FALSE(d.value_name.empty());
    REQUIRE((d.read != nullptr && d.write != nullptr));
    CHECK(d.help_line().find("Default " + d.default_text) != std::string::npos);
    CHECK(lf::find_param(d.name) == &d);
    CHECK(lf::find_param(d.json_key) == &d);
    // The value written for the defaults reads back to the same settings.
    for (lf::Algorithm a : d.algorithms) {
      const lf::RenderSettings s = lf::default_settings(grid, a);
      lf::RenderSettings t = s;
      const nlohmann::json v = d.write(s, grid);
      d.read(t, lf::json_param_text(v, d.json_key), d.name);
      CHECK(d.write(t, grid) == v);
    }
    // Garbage is refused with the name and the value.
    lf::RenderSettings s;
    bool refused = false;
    try {
      d.read(s, "x", "--" + d.name);
    } catch (const lf::InputError& e) {
      refused = std::string(e.what()).find("--" + d.name + " x: ") == 0;
    }
    CHECK(refused);
  }
  for (const lf::OldSpelling& o : lf::old_spellings()) {
    CAPTURE(o.old_name);
    const lf::OldSpelling* old = nullptr;
    REQUIRE(lf::find_param(o.old_name, &old) != nullptr);
    CHECK(old == &o);
    CHECK(lf::find_param(o.old_name)->name == o.name);
    CHECK(o.note.find("deprecated") == 0);
  }
}

TEST_CASE("param table: plans take every row's key for its algorithms and refuse it for others") {
  const lf::LensletGrid grid = lf::make_demo_light_field({15, 4, 5}).grid;
  for (const lf::ParamDef& d : lf::param_table())
    for (lf::Algorithm a : kAll) {
      CAPTURE(d.name);
      CAPTURE(lf::algorithm_name(a));
      lf::RenderSettings s = lf::default_settings(grid, d.applies_to(a) ? a : d.algorithms[0]);
      const nlohmann::json value = d.write(s, grid);
      const std::string err = plan_error(a, d.json_key, value);
      if (d.applies_to(a))
        CHECK(err == "");
      else
        CHECK(err.find(d.json_key + " applies to " + lf::algorithm_list(d.algorithms) +
                       " only, not " + lf::algorithm_name(a)) != std::string::npos);
    }
  // A key outside the table is unknown, listing the table's keys.
  const std::string err = plan_error(lf::Algorithm::SSP, "patch", 3);
  CHECK(err.find("patch: unknown key") != std::string::npos);
  for (const lf::ParamDef& d : lf::param_table()) CHECK(err.find(d.json_key) != std::string::npos);
}

TEST_CASE("param table: old spellings still load in plans, with a deprecation note") {
  const lf::Plan p = plan_with(lf::Algorithm::SSPB, "sigma_x", 3);
  REQUIRE(p.notes.size() == 1);
  CHECK(p.notes[0].find("sigma_x: deprecated: use \"sigma\"") != std::string::npos);
  CHECK(p.images[0].settings.sigma_x == 3);
  CHECK(p.images[0].settings.sigma_y == lf::kDefaultSigma);
  CHECK(plan_with(lf::Algorithm::SSPB, "sigma", nlohmann::json::array({3, 4}))
            .images[0]
            .settings.sigma_y == 4);
  // The file content's old "mi"/"offset" are read as the camera's mi_pitch/grid_origin.
  CHECK(plan_error(lf::Algorithm::SSPB, "sigma", nlohmann::json::array({3, 0}))
            .find("sigma 0: must be a number > 0") != std::string::npos);
}

TEST_CASE("param table: the viewer has a control for every row it shows, and no other") {
  std::set<std::string> shown;
  for (int t = 0; t < lfapp::kTabCount; ++t)
    for (const lf::ParamDef* d : lfapp::tab_params(lfapp::Tab(t))) shown.insert(d->name);
  std::set<std::string> viewer_rows;
  for (const lf::ParamDef& d : lf::param_table())
    if (d.viewer) viewer_rows.insert(d.name);
  CHECK(shown == viewer_rows);
  const auto& controls = lfapp::panel_controls();
  CHECK(std::set<std::string>(controls.begin(), controls.end()) == viewer_rows);
}
