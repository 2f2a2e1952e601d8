#include "report/report.hpp"

#include "core/atomic_file.hpp"
#include "report/replay.hpp"

namespace laylearn {
namespace fs = std::filesystem;

Plot layer_curve_plot(const LayerReport& l) {
  Plot plot;
  plot.title = "layer " + l.name + ": " + l.task + " learned by " + l.learner;
  plot.x_label = "iteration";
  plot.y_label = l.score_unit.empty() ? "score" : l.score_unit;
  if (l.binary) plot.y_range = {0.0, 1.0};
  PlotSeries curve{
      "score of each iteration's base policy" + std::string(l.binary ? " (Wilson 95% bars)" : ""),
      {},
      true};
  bool any_batch = false;
  for (const CurvePoint& c : l.curve) {
    PlotPoint p{static_cast<double>(c.iteration + 1), c.score, std::nullopt, std::nullopt};
    // Bars only for success rates, as the paper's Fig. 5.
    if (l.binary && c.ci95) {
      p.lo = c.ci95->lo;
      p.hi = c.ci95->hi;
    }
    any_batch = any_batch || c.source != "base";
    curve.points.push_back(p);
  }
  if (any_batch) curve.title = "mean score of each iteration's batch";
  plot.series.push_back(curve);
  if (l.final_score) {
    // The learned policy is the base after the last update: one place right of the curve.
    PlotPoint p{static_cast<double>(l.iterations + 1), l.final_score->value, std::nullopt,
                std::nullopt};
    if (l.final_score->ci95) {
      p.lo = l.final_score->ci95->lo;
      p.hi = l.final_score->ci95->hi;
    }
    plot.series.push_back(
        {"learned policy, " + std::to_string(l.final_score->trials) + " fresh trials (95% bar)",
         {p},
         false});
  }
  return plot;
}

ReportFiles write_report(const fs::path& dir, std::ostream& log, const ReportExtras& extras) {
  const RunReport run = read_run(dir);
  ReportFiles files{dir / "report.md", dir / "report.json", {}, {}, {}};
  std::vector<std::string> plots, replays;
  std::size_t with_traces = 0;
  for (const LayerReport& l : run.layers) with_traces += l.traces.empty() ? 0 : 1;
  for (const LayerReport& l : run.layers) {
    std::string plot_name;
    if (!l.task.empty()) {
      fs::create_directories(dir / "plots");
      const fs::path svg = dir / "plots" / (l.name + ".svg");
      try {
        write_svg_plot(layer_curve_plot(l), svg);
        plot_name = "plots/" + l.name + ".svg";
        files.plots.push_back(svg);
      } catch (const PlotError& e) {
        files.warnings.push_back("no plot for layer " + l.name + ": " + e.what());
        log << "warning: " << files.warnings.back() << std::endl;
      }
    }
    plots.push_back(plot_name);
    std::string replay_name;
    if (!l.traces.empty()) {
      replay_name = with_traces == 1 ? "replay.html" : "replay-" + l.name + ".html";
      write_replay(l.traces, std::nullopt, dir / replay_name, "layer " + l.name);
      files.replays.push_back(dir / replay_name);
    }
    replays.push_back(replay_name);
  }
  nlohmann::ordered_json j = report_json(run);
  for (const auto& [key, value] : extras.json.items()) j[key] = value;
  write_file_atomically(files.json, j.dump(2) + "\n");
  std::string md = report_markdown(run, plots, replays);
  if (!extras.lead.empty()) {
    const std::size_t after_title = md.find("\n\n");
    md.insert(after_title == std::string::npos ? md.size() : after_title + 2, extras.lead + "\n");
  }
  if (!extras.markdown.empty()) md += extras.markdown;
  write_file_atomically(files.markdown, md);
  return files;
}

}  // namespace laylearn
