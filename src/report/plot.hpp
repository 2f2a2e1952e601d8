// Line plots written as SVG by gnuplot (Debian gnuplot-nox): learning curves with optional error
// bars, several series to a plot (the paper's Fig. 5 draws gaits A, B and C together).
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "report/gnuplot.hpp"  // PlotError

namespace laylearn {

struct PlotPoint {
  double x = 0, y = 0;
  std::optional<double> lo, hi;  // an error bar from lo to hi, when both are set
};

struct PlotSeries {
  std::string title;
  std::vector<PlotPoint> points;
  bool connect = true;  // draw lines between the points (false: points only)
};

struct Plot {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  std::optional<std::pair<double, double>> y_range;  // e.g. [0, 1] for success rates
  int width = 720, height = 440;                     // SVG size in pixels
};

// The gnuplot script for `plot` with its data inline, writing to `svg`.
std::string gnuplot_script(const Plot& plot, const std::filesystem::path& svg);
// Writes the script beside the SVG (same name, .gp) and runs gnuplot on it (the program named by
// $LAYLEARN_GNUPLOT, else `gnuplot` on PATH). Throws PlotError.
void write_svg_plot(const Plot& plot, const std::filesystem::path& svg);

}  // namespace laylearn
