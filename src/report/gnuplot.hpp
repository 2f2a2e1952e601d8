// gnuplot (Debian gnuplot-nox), the one way every plot runs it: the reports' curves
// (report/plot.hpp), the reproduction's Fig. 5 and the learner comparisons' bands
// (compare/comparison_plot.hpp).
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace laylearn {

// gnuplot could not be found, run, or it failed; what() says why (and how to install it).
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `s` as a gnuplot single-quoted string: taken literally but for a quote, written doubled; a
// newline (which would end the script's line) is left out.
std::string gnuplot_quoted(const std::string& s);

// The program: $LAYLEARN_GNUPLOT when set (a path, or a name looked up on PATH), else `gnuplot`
// on PATH. PlotError naming Debian's gnuplot-nox when there is none.
std::filesystem::path gnuplot_program();

// Runs `program` on the script file `script` with `dir` as its working directory (the script's
// relative paths start there), its standard output discarded. PlotError when it cannot start or
// fails (exit status or signal, and the script, in what()).
void run_gnuplot(const std::filesystem::path& program, const std::filesystem::path& script,
                 const std::filesystem::path& dir);

}  // namespace laylearn
