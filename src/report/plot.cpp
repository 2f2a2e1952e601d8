#include "report/plot.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/format.hpp"

extern char** environ;

namespace laylearn {
namespace fs = std::filesystem;
namespace {

// gnuplot's single-quoted strings take everything literally except '' for a quote.
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c != '\n')
      out += c;
  }
  return out + "'";
}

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
  const char* from_env = std::getenv("LAYLEARN_GNUPLOT");
  std::string program = from_env != nullptr && *from_env != '\0' ? from_env : "gnuplot";
  std::string arg = script.string();
  char* argv[] = {program.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv, environ);
  if (rc != 0) {
    throw PlotError("cannot run " + program + " (" + std::strerror(rc) +
                    "): install Debian's gnuplot-nox");
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(svg)) {
    throw PlotError(program + " failed on " + script.string());
  }
}

}  // namespace laylearn
