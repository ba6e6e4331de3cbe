// The model-based parts of a test's report section: Scheffe's ANOVA and
// the JOD scales.
#include <cmath>
#include <cstdio>
#include <map>

#include "analyze/report_sections.hpp"

namespace lfapp::report {
namespace la = lf::analysis;

namespace {

std::string term_label(const std::string& name) {
  static const std::map<std::string, std::string> names = {
      {"main effect", "Main effects"},
      {"main x subject", "Main effects x subjects"},
      {"combination", "Combination effects (gamma)"},
      {"order effect", "Order effect (delta)"},
      {"order x subject", "Order effect x subjects"},
      {"error", "Error"},
      {"total", "Total"}};
  const auto it = names.find(name);
  return it == names.end() ? name : it->second;
}

std::string p_text(double p) {
  if (!std::isfinite(p)) return "";
  if (p < 0.0001) return "< 0.0001";
  return format_number("%.4f", p);
}

}  // namespace

void scheffe_part(Section& s, const ReportInput& in, int test) {
  const la::Analysis& a = *in.analysis;
  const std::string pre = test_prefix(test);
  s.markdown += "### Scheffe's paired comparison\n\n";
  for (const auto& su : a.scheffe) {
    const la::Unit& u = a.units[su.unit];
    if (u.test != test) continue;
    s.markdown += "#### " + u.name + "\n\n";
    if (!su.result) {
      s.markdown += "Not computed: " + su.skipped + ".\n\n";
      continue;
    }
    const la::ScheffeResult& r = *su.result;
    const bool small =
        su.participants < la::kMinScheffeParticipants;  // F, p and the yardstick mean nothing yet
    const bool ura = r.variation == la::ScheffeVariation::Ura;
    s.markdown += std::string(ura ? "Ura's variation (both orders, with an order effect)"
                                  : "Nakaya's variation (one order per pair, no order effect)") +
                  ". ";
    s.markdown +=
        std::to_string(r.subjects) + " subjects (one subject = one " + su.subjects + ")" +
        (su.excluded ? ", " + std::to_string(su.excluded) + " left out for an incomplete design"
                     : "") +
        (ura ? "; order effect delta = " + format_number("%+.4f", r.order_effect) +
                   " (positive: the left image is favoured)"
             : std::string()) +
        ".\n\n";
    Table me{pre + "scheffe-" + slug(u.name) + "-effects",
             "Main effects (average preference, -3..3) of " + u.name,
             {"Condition", "Main effect (average preference, -3..3)"},
             {}};
    for (size_t i = 0; i < u.conditions.size(); ++i)
      me.add({text(u.conditions[i]), number(r.main_effects[i], 4, true)});
    put(s, me);
    Table av{pre + "scheffe-" + slug(u.name) + "-anova",
             "Analysis of variance of " + u.name,
             {"Source", "Sum of squares", "df", "Mean square", "F", "p"},
             {}};
    for (const auto& term : r.terms)
      av.add({text(term_label(term.name)), number(term.ss, 4), count(term.df),
              term.name == "total" ? missing("") : number(term.ms, 4),
              small && std::isfinite(term.f) ? not_available(la::kMinScheffeParticipants)
                                             : number(term.f, 4),
              small && std::isfinite(term.p) ? not_available(la::kMinScheffeParticipants)
              : std::isfinite(term.p)        ? Cell{p_text(term.p), format_number("%.10g", term.p)}
                                             : missing("")});
    put(s, av);
    if (ura && su.subject_participants.size() == static_cast<size_t>(r.subjects)) {
      // The individual order effects: who favours the left (or right) image.
      Table od{pre + "scheffe-" + slug(u.name) + "-order",
               "Order effect per subject (delta_l, deviation from delta; positive: favours the "
               "left image)",
               {"Participant", "delta_l"},
               {}};
      for (int l = 0; l < r.subjects; ++l)
        od.add({text(in.data->participants[su.subject_participants[l]]),
                number(r.subject_order[l], 4, true)});
      put(s, od);
    }
    if (r.tested_against == "subject interactions")
      s.markdown +=
          "No error degrees of freedom are left (two conditions): the main and order effects are "
          "tested "
          "against their interactions with the subjects (random subjects; for two conditions this "
          "is the "
          "paired t-test), and the yardstick uses the main x subjects mean square.\n\n";
    if (small) {
      s.markdown +=
          "F tests, p and the yardstick: " + not_available_text(la::kMinScheffeParticipants) +
          ".\n\n";
    } else if (std::isfinite(r.yardstick_05)) {
      s.markdown += "Yardstick (Tukey HSD on the main effects): Y(0.05) = " +
                    format_number("%.4f", r.yardstick_05) +
                    ", Y(0.01) = " + format_number("%.4f", r.yardstick_01) + ".";
      std::string diff;
      for (size_t i = 0; i < u.conditions.size(); ++i)
        for (size_t j = i + 1; j < u.conditions.size(); ++j)
          if (r.differs(static_cast<int>(i), static_cast<int>(j)))
            diff +=
                std::string(diff.empty() ? "" : "; ") + u.conditions[i] + " vs " + u.conditions[j] +
                (r.differs(static_cast<int>(i), static_cast<int>(j), 0.01) ? " (1 %)" : " (5 %)");
      s.markdown += diff.empty() ? " No two conditions differ significantly.\n\n"
                                 : " Significant differences: " + diff + ".\n\n";
    } else {
      s.markdown += "Too few subjects for F tests or a yardstick.\n\n";
    }
  }
}

void jod_part(Section& s, const ReportInput& in, int test) {
  const la::Analysis& a = *in.analysis;
  const std::string pre = test_prefix(test);
  s.markdown += "### Quality scales in JOD (Thurstone Case V)\n\n";
  for (const auto& j : a.jod) {
    const la::Unit& u = a.units[j.unit];
    if (u.test != test) continue;
    s.markdown +=
        "#### " + u.name + "\n\n" + std::to_string(j.observers) + " participants, " +
        std::to_string(j.result.resamples) + " bootstrap resamples" +
        (j.unanimous_only
             ? "; **every pair was unanimous**: the distances are only bounded by the prior "
               "(read them as 'at least')"
             : "") +
        ".\n\n";
    if (u.conditions.size() == 2 && !j.unanimous_only)
      s.markdown +=
          "With two conditions the distance prior has no other pair to learn from: a bootstrap "
          "resample "
          "in which every vote goes one way has no finite optimum and lands near the optimiser's "
          "limit, "
          "which can stretch one end of the interval.\n\n";
    const bool small =
        j.observers < la::kMinBootstrapParticipants;  // resampling a handful says nothing
    if (small)
      s.markdown += "95 % confidence intervals and p-values: " +
                    not_available_text(la::kMinBootstrapParticipants) + ".\n\n";
    Table jt{pre + "jod-" + slug(u.name),
             "JOD scale of " + u.name + " (mean 0)",
             {"Condition", "JOD", "95 % CI low", "95 % CI high"},
             {}};
    for (size_t i = 0; i < u.conditions.size(); ++i)
      jt.add(
          {text(u.conditions[i]), number(j.result.jod[i], 3, true),
           small ? not_available(la::kMinBootstrapParticipants) : number(j.result.low[i], 3, true),
           small ? not_available(la::kMinBootstrapParticipants)
                 : number(j.result.high[i], 3, true)});
    put(s, jt);
    if (u.conditions.size() > 1) {
      Table pt{pre + "jod-" + slug(u.name) + "-p",
               "Differences and their two-tailed p (bootstrap covariance)",
               {"Condition i", "Condition j", "JOD i - j", "p"},
               {}};
      for (size_t i = 0; i < u.conditions.size(); ++i)
        for (size_t k2 = i + 1; k2 < u.conditions.size(); ++k2) {
          const double pv = j.result.p_value(static_cast<int>(i), static_cast<int>(k2));
          pt.add({text(u.conditions[i]), text(u.conditions[k2]),
                  number(j.result.jod[i] - j.result.jod[k2], 3, true),
                  small ? not_available(la::kMinBootstrapParticipants)
                        : Cell{p_text(pv), format_number("%.10g", pv)}});
        }
      put(s, pt);
    }
  }
}

}  // namespace lfapp::report
