// comparison.svg: the learners' mean curves with their 95% bands, drawn by gnuplot (Debian
// gnuplot-nox) from a generated script and data files kept beside it for re-plotting.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace laylearn {

// The gnuplot program on PATH; std::runtime_error saying how to install it when there is none.
std::filesystem::path find_gnuplot();

// Writes `plot_dir`/<learner>.dat and `plot_dir`/comparison.gp for `comparison`
// (comparison_json) and runs `gnuplot` on them to write `svg`. std::runtime_error if gnuplot
// fails.
void plot_comparison(const nlohmann::ordered_json& comparison,
                     const std::filesystem::path& plot_dir, const std::filesystem::path& svg,
                     const std::filesystem::path& gnuplot);

}  // namespace laylearn
