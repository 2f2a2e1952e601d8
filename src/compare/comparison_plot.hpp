// comparison.svg: the learners' mean curves with their 95% bands, drawn by gnuplot (Debian
// gnuplot-nox) from a generated script and data files kept beside it for re-plotting.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace laylearn {

// Writes `plot_dir`/<learner>.dat and `plot_dir`/comparison.gp for `comparison`
// (comparison_json) and runs `gnuplot` (report/gnuplot.hpp's gnuplot_program()) on them to write
// `svg`. PlotError if gnuplot fails.
void plot_comparison(const nlohmann::ordered_json& comparison,
                     const std::filesystem::path& plot_dir, const std::filesystem::path& svg,
                     const std::filesystem::path& gnuplot);

}  // namespace laylearn
