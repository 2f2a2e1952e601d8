#include "compare/comparison_plot.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/format.hpp"
#include "report/gnuplot.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

using ojson = nlohmann::ordered_json;

// Colour-blind-safe (Okabe & Ito 2008), one per learner in list order.
const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                "#E69F00", "#56B4E9", "#000000", "#F0E442"};

std::string quoted(const std::string& s) { return gnuplot_quoted(s); }

// The mean curve as a step function (the recommendation holds until the next one), drawn on to
// x_end: columns trials, mean, band low, band high; the band cut to `range` ([lo, hi], or null
// for none): a t-interval of a success rate can reach below 0 or above 1, the rate cannot.
std::string curve_data(const ojson& curve, double x_end, const ojson& range) {
  std::ostringstream s;
  const ojson* last = nullptr;
  const auto inside = [&](double v) {
    return range.is_array() ? std::clamp(v, range[0].get<double>(), range[1].get<double>()) : v;
  };
  auto row = [&](double x, const ojson& p) {
    const ojson& ci = p["ci95"];
    const std::string mean = fmt_num(p["score"].get<double>());
    s << fmt_num(x) << " " << mean << " "
      << (ci.is_null() ? mean : fmt_num(inside(ci[0].get<double>()))) << " "
      << (ci.is_null() ? mean : fmt_num(inside(ci[1].get<double>()))) << "\n";
  };
  for (const ojson& p : curve) {
    const double x = p["trials"].get<double>();
    if (last) row(x, *last);
    row(x, p);
    last = &p;
  }
  if (last && (*last)["trials"].get<double>() < x_end) row(x_end, *last);
  return s.str();
}

}  // namespace

void plot_comparison(const ojson& c, const fs::path& plot_dir, const fs::path& svg,
                     const fs::path& gnuplot) {
  fs::create_directories(plot_dir);
  // A little past the budget, so that a recommendation made at the last trial shows as a level.
  const double x_end = c["budget_trials"].get<double>() * 1.04;
  const bool bands = c["seeds"].size() > 1;
  std::ostringstream gp;
  // No absolute path: the folder is often copied (docs/results/ holds such copies).
  gp << "# Made by `laylearn compare`; re-plot in this folder with: gnuplot comparison.gp\n"
     << "set terminal svg size 960,600 font 'sans,13' background rgb 'white'\n"
     << "set output 'comparison.svg'\n"
     << "set title "
     << quoted(c["layer"].get<std::string>() + ": score of the recommended policy (" +
               (bands ? "mean over seeds, 95% band" : "one seed") + ")")
     << " noenhanced\n"
     << "set xlabel 'learning trials'\n"
     << "set ylabel "
     << quoted(c["score_unit"].get<std::string>() + " on " +
               std::to_string(c["curve_trials"].get<int>()) + " fresh trials")
     << " noenhanced\n"
     << "set key below noenhanced\nset grid\n"
     << "set xrange [0:" << fmt_num(x_end) << "]\n"
     << "set style fill transparent solid 0.15 noborder\n";
  std::vector<std::string> layers;
  std::size_t i = 0;
  for (const auto& [name, l] : c["learners"].items()) {
    const std::string file = name + ".dat";
    write_file_atomically(plot_dir / file,
                          curve_data(l["curve"], x_end, c.value("score_range", ojson())));
    const std::string colour = quoted(kColours[i++ % std::size(kColours)]);
    if (bands) {
      layers.push_back(quoted(file) + " using 1:3:4 with filledcurves lc rgb " + colour +
                       " notitle");
    }
    layers.push_back(quoted(file) + " using 1:2 with lines lw 2 lc rgb " + colour + " title " +
                     quoted(name));
  }
  layers.push_back(fmt_num(c["reference"]["score"].get<double>()) +
                   " with lines dt 2 lw 1 lc rgb 'gray40' title " +
                   quoted(c["reference"]["learner"].get<std::string>() + "'s final level"));
  gp << "plot " << join(layers, ", \\\n     ") << "\n";
  write_file_atomically(plot_dir / "comparison.gp", gp.str());
  run_gnuplot(gnuplot, "comparison.gp", plot_dir);
  // gnuplot writes in place; the rename makes the finished plot appear whole.
  fs::rename(plot_dir / "comparison.svg", svg);
  fsync_directory(svg.parent_path());
}

}  // namespace laylearn
