#include "report/plot.hpp"

#include <fstream>
#include <sstream>

#include "core/format.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

std::string quoted(const std::string& s) { return gnuplot_quoted(s); }

bool has_bars(const PlotSeries& s) {
  for (const PlotPoint& p : s.points) {
    if (p.lo && p.hi) return true;
  }
  return false;
}

}  // namespace

std::string gnuplot_script(const Plot& plot, const fs::path& svg) {
  std::ostringstream g;
  g << "set terminal svg size " << plot.width << "," << plot.height
    << " noenhanced font 'sans,12' background rgb 'white'\n"
    << "set output " << quoted(svg.string()) << "\n"
    << "set title " << quoted(plot.title) << "\n"
    << "set xlabel " << quoted(plot.x_label) << "\n"
    << "set ylabel " << quoted(plot.y_label) << "\n"
    << "set grid\nset key outside bottom center horizontal\nset offsets 0.5, 0.5, 0, 0\n";
  if (plot.y_range) {
    g << "set yrange [" << fmt_num(plot.y_range->first) << ":" << fmt_num(plot.y_range->second)
      << "]\n";
  }
  std::vector<std::string> parts;
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const PlotSeries& s = plot.series[i];
    if (s.points.empty()) continue;
    const bool bars = has_bars(s);
    g << "$s" << i << " << EOD\n";
    for (const PlotPoint& p : s.points) {
      g << fmt_num(p.x) << " " << fmt_num(p.y);
      // A point without a bar gets a zero-length one, so one style serves the whole series.
      if (bars) g << " " << fmt_num(p.lo.value_or(p.y)) << " " << fmt_num(p.hi.value_or(p.y));
      g << "\n";
    }
    g << "EOD\n";
    std::string style =
        bars ? (s.connect ? "yerrorlines" : "yerrorbars") : (s.connect ? "linespoints" : "points");
    parts.push_back("$s" + std::to_string(i) + " using 1:2" + (bars ? ":3:4" : "") + " with " +
                    style + " pointtype 7 pointsize 0.8 linewidth 1.5 title " + quoted(s.title));
  }
  if (parts.empty()) {
    g << "set label 1 'no data yet' at graph 0.5, graph 0.5 center\nplot [0:1] [0:1] NaN notitle\n";
  } else {
    g << "plot " << join(parts, ", \\\n     ") << "\n";
  }
  return g.str();
}

void write_svg_plot(const Plot& plot, const fs::path& svg) {
  fs::path script = svg;
  script.replace_extension(".gp");
  {
    std::ofstream out(script, std::ios::binary);
    out << gnuplot_script(plot, svg);
    if (!out) throw PlotError("cannot write " + script.string());
  }
  // The script's paths are as given, relative to the working directory: it runs there.
  run_gnuplot(gnuplot_program(), script, fs::current_path());
  if (!fs::exists(svg)) throw PlotError("gnuplot wrote no " + svg.string() + " from " + script.string());
}

}  // namespace laylearn
