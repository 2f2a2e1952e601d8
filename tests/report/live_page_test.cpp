#include "report/live_page.hpp"

#include <gtest/gtest.h>

#include "report/inline_svg.hpp"
#include "report/replay.hpp"
#include "report/trace.hpp"

namespace laylearn {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

LivePage a_page() {
  LayerReport layer;
  layer.name = "acq<1>";
  layer.task = "ball_acquisition";
  layer.learner = "policy_gradient";
  layer.score_unit = "success rate";
  layer.binary = true;
  layer.iterations = 2;
  layer.curve = {{0, 0.25, "base", 12, Interval{0.09, 0.53, "wilson"}},
                 {1, 0.5, "base", 12, Interval{0.25, 0.75, "wilson"}}};
  LiveSection s{.title = "acq<1>",
                .status = "running",
                .layer = layer,
                .progress = LiveProgress{.iterations = 2,
                                         .iterations_budget = 10,
                                         .trials = 192,
                                         .trials_planned = 960,
                                         .final_trials = 12,
                                         .robot_seconds = 1234.5,
                                         .elapsed_seconds = 125,
                                         .eta_seconds = 3725,
                                         .best_score = 0.5},
                .base = {{"approach_speed", "mm/s", 100, 112.5}, {"slowdown_dist", "mm", 300, 290}},
                .trace = std::nullopt,
                .trace_note = {}};
  LiveSection pending{.title = "gait", .status = "pending", .layer = std::nullopt,
                      .progress = std::nullopt, .base = {}, .trace = std::nullopt,
                      .trace_note = {}};
  return {.title = "laylearn run x.yaml",
          .state = LivePage::State::running,
          .updated = "2026-12-18 15:04:05",
          .stop_reason = {},
          .note = {},
          .refresh_seconds = 5,
          .sections = {s, pending},
          .warnings = {"warning: \"quoted\" & <b>"}};
}

TEST(LivePage, ARunningPageSaysWhereTheRunIsAndReloadsItself) {
  const std::string page = live_page_html(a_page());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>\n<html lang=\"en\">", 0), 0u);
  EXPECT_NE(page.find("running, last updated 2026-12-18 15:04:05"), std::string::npos);
  EXPECT_NE(page.find("<noscript><meta http-equiv=\"refresh\" content=\"5\"></noscript>"),
            std::string::npos);
  EXPECT_NE(page.find("location.reload(), 5000)"), std::string::npos);
  EXPECT_NE(page.find("<td class=\"n\">2/10</td><td class=\"n\">192/960 (+12 final)</td>"
                      "<td class=\"n\">1234.5 s</td><td class=\"n\">2 min 05 s</td>"
                      "<td class=\"n\">1 h 02 min</td><td class=\"n\">0.5</td>"),
            std::string::npos)
      << page;
  EXPECT_NE(page.find("<td>approach_speed</td><td>mm/s</td><td class=\"n\">100</td>"
                      "<td class=\"n\">112.5</td>"),
            std::string::npos);
  EXPECT_LT(page.find("approach_speed"), page.find("slowdown_dist"));
  EXPECT_NE(page.find("not begun"), std::string::npos);  // the pending layer
  // Input text is escaped wherever it appears.
  EXPECT_NE(page.find("<li>warning: &quot;quoted&quot; &amp; &lt;b&gt;</li>"), std::string::npos);
  EXPECT_EQ(page.find("acq<1>"), std::string::npos);
  // The curve: two points with their Wilson bars.
  EXPECT_EQ(count(page, "<circle"), 2u);
  EXPECT_EQ(count(page, "<svg"), 1u);
  EXPECT_EQ(page.find("http://"), std::string::npos);
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

TEST(LivePage, AFinishedOrStoppedPageNoLongerReloads) {
  LivePage p = a_page();
  p.state = LivePage::State::finished;
  std::string page = live_page_html(p);
  EXPECT_NE(page.find(">finished 2026-12-18 15:04:05<"), std::string::npos);
  EXPECT_EQ(page.find("http-equiv"), std::string::npos);
  EXPECT_EQ(page.find("location.reload"), std::string::npos);
  EXPECT_EQ(page.find("<script"), std::string::npos);
  p.state = LivePage::State::stopped;
  p.stop_reason = "robot 2 <died>";
  page = live_page_html(p);
  EXPECT_NE(page.find(">stopped 2026-12-18 15:04:05<"), std::string::npos);
  EXPECT_NE(page.find("<pre>robot 2 &lt;died&gt;</pre>"), std::string::npos);
  EXPECT_EQ(page.find("http-equiv"), std::string::npos);
  EXPECT_EQ(page.find("location.reload"), std::string::npos);
}

TEST(LivePage, TheLatestTracedTrialIsTheReplayPageInside) {
  LivePage p = a_page();
  const std::vector<TraceTrial> trials =
      read_traces({std::string(LAYLEARN_SOURCE_DIR) + "/tests/report/data/acquisition-trace.jsonl"});
  p.sections[0].trace = LiveTrace{.replay = replay_data({trials.front()}, "t"),
                                  .after_iteration = 2,
                                  .robot_seconds = 4.5,
                                  .traced = 2,
                                  .traced_robot_seconds = 9.25,
                                  .value = 1};
  const std::string page = live_page_html(p);
  const std::size_t at = page.find("<iframe title=\"replay\" srcdoc=\"&lt;!DOCTYPE html&gt;");
  ASSERT_NE(at, std::string::npos);
  // The replay page escaped into the attribute: no raw quote ends it early.
  const std::size_t end = page.find("\"></iframe>", at);
  ASSERT_NE(end, std::string::npos);
  EXPECT_EQ(page.substr(at, end - at).find('<', 1), std::string::npos);
  EXPECT_NE(page.find("after iteration 2 on a seed of its own (value 1, 4.5 s of robot time)"),
            std::string::npos);
  EXPECT_NE(page.find("2 traced so far, 9.2 s of robot time apart from the run"),
            std::string::npos);
}

TEST(InlineSvg, APlotWithoutPointsKeepsItsFrame) {
  Plot plot;
  plot.title = "t";
  plot.series.push_back({"curve", {}, true});
  const std::string svg = inline_svg_plot(plot);
  EXPECT_EQ(svg.rfind("<svg ", 0), 0u);
  EXPECT_NE(svg.find("no points yet"), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 6), "</svg>");
}

TEST(InlineSvg, PointsLieWhereTheirValuesSay) {
  Plot plot;
  plot.width = 400;
  plot.height = 300;
  plot.y_range = {0.0, 1.0};
  plot.series.push_back({"curve", {{1, 0, std::nullopt, std::nullopt}, {3, 1, 0.5, 1}}, true});
  const std::string svg = inline_svg_plot(plot);
  // Frame: x from 64 to 384, y from 28 (1) to 228 (0); x range 1..3 widened by 0.5 each side.
  EXPECT_NE(svg.find("<circle cx=\"117.3\" cy=\"228.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("<circle cx=\"330.7\" cy=\"28.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("y1=\"128.0\" y2=\"28.0\""), std::string::npos);  // the bar 0.5..1
  EXPECT_NE(svg.find("points=\"117.3,228.0 330.7,28.0 \""), std::string::npos);
}

}  // namespace
}  // namespace laylearn
