#include "analyze/report_sections.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>

namespace lfapp::report {
namespace la = lf::analysis;

namespace {

std::string order_name(la::Order o) {
  return o == la::Order::XY ? "XY" : "YX";
}

std::string winner_name(la::Winner w) {
  return w == la::Winner::A ? "A" : w == la::Winner::B ? "B" : "Draw";
}

std::string group_winner_name(const la::Dataset& d, const la::TestTables& t,
                              const la::GroupRow& g) {
  const la::PairInfo& p = d.pairs[g.pair];
  switch (g.stats.winner) {
    case la::GroupWinner::A:
      return image_label(d, t, p.a);
    case la::GroupWinner::B:
      return image_label(d, t, p.b);
    case la::GroupWinner::Draw:
      return "Draw";
    case la::GroupWinner::Inconclusive:
      return g.stats.complete ? "Inconclusive" : "Inconclusive (one order)";
  }
  return "";
}

}  // namespace

void put(Section& s, Table t) {
  s.markdown += to_markdown(t);
  s.tables.push_back(std::move(t));
}

std::string class_label(const la::ClassRow& c) {
  return c.side.empty() ? c.name : c.name + " (" + c.side + ")";
}

std::string image_label(const la::Dataset& d, const la::TestTables& t, int stimulus) {
  for (const auto& c : t.contents)
    for (const auto& iw : c.images)
      if (iw.stimulus == stimulus) return iw.label;
  return d.stimuli[stimulus].label;
}

Section overview_section(const ReportInput& in) {
  const la::Dataset& d = *in.data;
  Section s;
  s.markdown += "# Paired-comparison analysis\n\n";
  s.markdown += "Votes files:";
  for (const auto& f : in.files) s.markdown += " `" + f + "`";
  s.markdown += "\n\n";
  if (!in.session_file.empty()) s.markdown += "Session file: `" + in.session_file + "`\n\n";
  s.markdown += std::to_string(in.rows_read) + " votes read, " + std::to_string(d.training_votes) +
                " of them training (not analysed); " + std::to_string(d.judgements.size()) +
                " test votes from " + std::to_string(d.participants.size()) + " participants in " +
                std::to_string(d.tests.size()) + " test(s).\n\n";
  if (!in.skipped.empty()) {
    s.markdown += "**" + std::to_string(in.skipped.size()) +
                  " malformed rows were skipped** (`--skip-bad-rows`); they are listed in "
                  "`tables/bad-rows.csv`.\n\n";
    Table t{"bad-rows", "Skipped rows", {"File", "Line", "Reason"}, {}};
    for (const auto& b : in.skipped) t.add({text(b.file), count(b.line), text(b.reason)});
    s.tables.push_back(t);  // CSV only: the list can be long
  }
  for (const auto& n : d.notes) s.markdown += "Note: " + n + ".\n\n";
  if (!in.presentation_note.empty())
    s.markdown += "Presentation: " + in.presentation_note + ".\n\n";
  const la::AnalysisOptions& o = in.analysis->options;
  s.markdown +=
      "Method (thesis chapter 6 as corrected by the spec): `YX` votes are negated, so that a "
      "positive score "
      "favours image B (right in `XY`) and a negative one image A; IS is the mean of the votes "
      "within "
      "u +- 2s; INC/IPC are the shares of participants voting for A/B; a draw counts half a "
      "winning "
      "pair to each image. JOD scales: Thurstone Case V by maximum likelihood with pwcmp's "
      "Gaussian "
      "distance prior (1 JOD = 75 % preference; a 0 vote counts 1/2 to each side), 95 % CIs from " +
      std::to_string(o.bootstrap) + " bootstrap resamples of participants (seed " +
      std::to_string(o.seed) +
      "). Scheffe: Ura's variation, x = -vote (positive favours the left/first "
      "image).\n\n"
      "Markers: **(-)** marks image A of a pair (the left image of the XY order), which negative "
      "normalised scores favour; **(+)** marks image B, which positive ones favour. An algorithm "
      "shown with (-) or (+) was always image A or always image B in this test.\n\n"
      "Small panels: a statistic that needs a minimum panel says \"n/a (needs at least N "
      "participants)\": bootstrap CIs and their p-values " +
      std::to_string(la::kMinBootstrapParticipants) + ", dist_L " +
      std::to_string(la::kMinOutlierParticipants) + ", Scheffe's F tests and yardstick " +
      std::to_string(la::kMinScheffeParticipants) + ".\n\n";
  return s;
}

Section screening_section(const ReportInput& in) {
  const la::Analysis& a = *in.analysis;
  const la::ScreeningThresholds& th = a.options.screening;
  Section s;
  s.markdown += "## Observer screening\n\n";
  if (!in.excluded.empty()) {
    s.markdown += "**Excluded from this analysis** (`--exclude`): ";
    for (size_t k = 0; k < in.excluded.size(); ++k)
      s.markdown += (k ? "; " : "") + in.excluded[k].first + " (" + in.excluded[k].second + ")";
    s.markdown += ". Their votes are not in any table below.\n\n";
  }
  s.markdown +=
      "One row per participant, every measure with its threshold (docs/analysis.md, "
      "\"Screening\"):\n\n"
      "- *Consistence*: Kendall and Babington Smith's coefficient zeta from the circular triads of "
      "the "
      "participant's preferences (each pair won by the image preferred in most of its votes), "
      "averaged over the "
      "contents where they judged every pair of three or more images; 1 = no circular triad. "
      "Review below " +
      format_number("%.2f", th.min_consistence) +
      ".\n"
      "- *XY/YX agreement*: the share of pairs seen in both orders whose two normalised votes "
      "differ by at most "
      "one scale step. Review below " +
      format_number("%.2f", th.min_agreement) +
      ". (*Same sign*: the older, stricter measure, shown for reference.)\n"
      "- *dist_L* (pwcmp): the participant's log10-likelihood per compared pair under the JOD "
      "scale of all the "
      "others, dist_L = (Q1 - L) / IQR below the first quartile; " +
      not_available_text(la::kMinOutlierParticipants) + " otherwise. Review above " +
      format_number("%.2f", th.max_dist_l) +
      ".\n"
      "- *Response time*: the participant's median against the median of all participants' "
      "medians. Review "
      "below " +
      format_number("%.2f", th.min_rt_ratio) +
      ".\n\n"
      "Recommendation: **review** when " +
      std::to_string(la::kReviewMeasures) +
      " or more measures are past their thresholds (one alone happens to careful voters), else "
      "keep. Nothing "
      "is removed unless you rerun with `--exclude`.\n\n";
  Table t{
      "screening",
      "Observer screening",
      {"Participant", "Votes", "Pairs in both orders", "Same sign", "XY/YX agreement (within 1)",
       "Contents with triads", "Circular triads", "Consistence zeta", "L (log10 per pair)",
       "dist_L", "Median RT [ms]", "RT / panel", "Past threshold", "Recommendation"},
      {}};
  int review = 0;
  for (const auto& p : a.screening) {
    std::string past;
    for (const auto& r : p.review) past += (past.empty() ? "" : ", ") + r;
    review += p.recommend_review;
    const bool triads = p.triad_units > 0;
    t.add({text(p.participant), count(p.votes), count(p.both_orders),
           std::isfinite(p.consistency) ? percent(100 * p.consistency) : missing(""),
           std::isfinite(p.agreement) ? percent(100 * p.agreement) : missing(""),
           count(p.triad_units), triads ? count(p.circular_triads) : missing(""),
           triads ? number(p.consistence, 3) : missing(""), number(p.log_likelihood, 3),
           p.dist_l_known ? number(p.dist_l, 2) : not_available(la::kMinOutlierParticipants),
           number(p.median_rt_ms, 0), number(p.rt_ratio, 2), text(past),
           text(p.recommend_review ? "review" : "keep")});
  }
  put(s, t);
  s.markdown += std::to_string(review) + " participant(s) recommended for review.\n\n";
  return s;
}

Section test_section(const ReportInput& in, int test, const std::string& chart_dir, bool charts,
                     std::vector<std::string>* chart_files) {
  const la::Dataset& d = *in.data;
  const la::Analysis& a = *in.analysis;
  const la::TestTables& t = a.tests[test];
  const la::TestInfo& info = d.tests[test];
  const std::string pre = test_prefix(test);
  Section s;
  s.markdown += "## Test " + std::to_string(test + 1) + ": " + info.title +
                (info.title != info.id ? " (`" + info.id + "`)" : "") + "\n\n";
  const int m = static_cast<int>(t.presentations.size()), k = static_cast<int>(t.groups.size());
  s.markdown +=
      std::to_string(k) + " pairs, " + std::to_string(m) + " presentations (pairs x orders).\n\n";
  auto chart = [&](const std::vector<std::string>& files, const std::string& caption) {
    for (const auto& f : files) {
      s.markdown += "![" + caption + "](" + f + ")\n\n";
      chart_files->push_back(f);
    }
  };
  if (t.compares_classes) {
    s.markdown += "### Individual analysis\n\n";
    Table ind{pre + "individual",
              "Winning individual analysis with avg. algorithm confidence and avg. overall score",
              {"Winner", "Winning Pairs [0, " + std::to_string(m) + "]",
               "Winning Pairs Percentage [0, 100 %]", "Avg. Algorithm Confidence [0, 100 %]",
               "Avg. Overall Score [-3, 3]"},
              {}};
    bool first = true;
    for (const auto& c : t.classes) {
      ind.add({text(class_label(c)), count(c.winning_pairs), percent(c.share),
               percent(c.confidence), first ? number(t.overall_score, 2, true) : missing("")});
      first = false;
    }
    ind.add({text("Draw"), count(t.draws.winning_pairs), percent(t.draws.share),
             percent(t.draws.confidence), missing("")});
    ind.add({text("Total"), count(m), percent(m ? 100 : 0), missing(""), missing("")});
    put(s, ind);
    s.markdown += "### Group analysis\n\n";
    Table grp{pre + "groups",
              "Winning group analysis",
              {"Winner", "Winning Groups [0, " + std::to_string(k) + "]",
               "Winning Groups Percentage [0, 100 %]"},
              {}};
    for (const auto& c : t.classes)
      grp.add({text(c.name), count(c.winning_groups), percent(c.group_share)});
    if (t.draw_groups)
      grp.add({text("Draw"), count(t.draw_groups), percent(k ? 100.0 * t.draw_groups / k : 0)});
    grp.add({text("Inconclusive"), count(t.inconclusive_groups),
             percent(k ? 100.0 * t.inconclusive_groups / k : 0)});
    grp.add({text("Total"), count(k), percent(k ? 100 : 0)});
    put(s, grp);
    if (charts) chart(class_chart(in, test, chart_dir), "Winning pairs and groups");
  }
  if (!t.contents.empty()) {
    s.markdown += "### Per content\n\n";
    for (const auto& c : t.contents) {
      const std::string name = d.contents[c.content];
      s.markdown += "#### " + name + "\n\n";
      if (!c.varied.empty()) {
        s.markdown += "Varied:";
        for (const auto& v : c.varied) s.markdown += " `" + v + "`";
        s.markdown += "\n\n";
      }
      Table comb{pre + "content-" + slug(name) + "-groups",
                 "Group analysis combinations results for " + name,
                 {"Image A (-)", "Image B (+)", "Image A Winning Pairs [0, 2]",
                  "Image B Winning Pairs [0, 2]", "Avg. Group Confidence [0, 100 %]",
                  "Avg. Group Score [-3, 3]", "Group Winner"},
                 {}};
      for (int gi : c.groups) {
        const la::GroupRow& g = t.groups[gi];
        const la::PairInfo& p = d.pairs[g.pair];
        comb.add({text(image_label(d, t, p.a)), text(image_label(d, t, p.b)), count(g.stats.wins_a),
                  count(g.stats.wins_b), percent(g.stats.confidence),
                  number(g.stats.score, 2, true), text(group_winner_name(d, t, g))});
      }
      comb.add({text("Total"), missing(""), count(c.presentations), missing(""), missing(""),
                missing(""), missing("")});
      put(s, comb);
      Table img{pre + "content-" + slug(name) + "-images",
                "Winning individual analysis results for " + name,
                {"Image", "Winning Pairs [0, " + std::to_string(c.presentations) + "]",
                 "Winning Pairs Percentage [0, 100 %]"},
                {}};
      for (const auto& iw : c.images)
        img.add({text(iw.label), count(iw.winning_pairs), percent(iw.share)});
      img.add({text("Total"), count(c.presentations), percent(c.presentations ? 100 : 0)});
      put(s, img);
    }
    for (const auto& avg : t.averages) {
      s.markdown += "### Average over contents: " + avg.title + "\n\n";
      Table at{pre + "average-" + slug(avg.title),
               "Average individual analysis results (" + avg.title + ")",
               {"Image", "Contents", "Avg. Winning Pairs Percentage [0, 100 %]"},
               {}};
      double total = 0;
      for (const auto& r : avg.rows)
        at.add({text(r.label), count(r.contents), percent(r.share)}), total += r.share;
      at.add({text("Total"), missing(""), percent(total)});
      put(s, at);
    }
    if (charts) chart(parameter_charts(in, test, chart_dir), "Winning pairs per content");
  }
  scheffe_part(s, in, test);
  jod_part(s, in, test);
  if (charts) chart(jod_chart(in, test, chart_dir), "JOD scales with 95 % confidence intervals");
  // Presentations: every statistic.
  s.markdown += "### Presentations\n\n";
  Table pr{pre + "presentations",
           "Individual analysis of every presentation (normalised: + favours B)",
           {"Pair", "Order", "Image A", "Image B", "N", "Mean u", "Std s", "IS", "Kept", "INC",
            "IPC", "IC", "Winner"},
           {}};
  for (const auto& row : t.presentations) {
    const la::PairInfo& p = d.pairs[row.pair];
    const la::PresentationStats& st = row.stats;
    pr.add({text(p.id), text(order_name(row.order)), text(image_label(d, t, p.a)),
            text(image_label(d, t, p.b)), count(st.n), number(st.mean, 2, true), number(st.sd, 2),
            number(st.score, 2, true), count(st.kept), percent(st.negative_confidence),
            percent(st.positive_confidence), percent(st.confidence), text(winner_name(st.winner))});
  }
  put(s, pr);
  return s;
}

}  // namespace lfapp::report
