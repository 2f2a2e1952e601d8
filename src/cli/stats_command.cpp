// `laylearn stats`: the project's statistics (core/stats.hpp) for programs outside it, so the
// analysis scripts (scripts/t_interval.py) take their intervals from the same code as the reports
// instead of computing them again (docs/report.md, "Intervals").
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/stats.hpp"

namespace laylearn::cli {
namespace {

// `text` as a finite double, all of it; otherwise an InputError naming where it came from.
double number(const std::string& text, const std::string& where) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v))
    throw InputError("the command line", where, "a finite number", "'" + text + "'");
  return v;
}

long count(const std::string& text, const std::string& where) {
  const double v = number(text, where);
  if (v < 0 || v != std::floor(v) || v > 1e15)
    throw InputError("the command line", where, "a whole number >= 0", "'" + text + "'");
  return static_cast<long>(v);
}

nlohmann::ordered_json interval(const std::pair<double, double>& ci) {
  return nlohmann::ordered_json::array({ci.first, ci.second});
}

void mean(const std::vector<std::string>& args) {
  std::vector<double> xs;
  std::string where = "VALUES";
  std::vector<std::string> words = args;
  if (words.empty()) {  // the values from standard input, separated by white space
    words.assign(std::istream_iterator<std::string>(std::cin), {});
    where = "standard input";
  }
  for (std::size_t i = 0; i < words.size(); ++i)
    xs.push_back(number(words[i], where + " value " + std::to_string(i + 1)));
  if (xs.empty()) throw InputError("the command line", where, "at least one number", "none");
  const MeanT95 m = mean_t95(xs);
  nlohmann::ordered_json out{{"n", xs.size()}, {"mean", m.mean}, {"ci95", nullptr}};
  if (m.ci95) out["ci95"] = interval(*m.ci95);
  std::cout << out.dump() << "\n";
}

}  // namespace

void add_stats_command(CLI::App& app) {
  auto* stats = app.add_subcommand("stats",
                                   "The project's 95% intervals for other programs, as one line of "
                                   "JSON (docs/report.md, Intervals)");
  stats->require_subcommand(1);

  auto* m = stats->add_subcommand(
      "mean",
      "Mean and Student's t 95% interval of VALUES (or of standard input's numbers): "
      "{\"n\", \"mean\", \"ci95\": [lo, hi] or null for one value}");
  auto values = std::make_shared<std::vector<std::string>>();
  m->add_option("values", *values, "The numbers; none: read them from standard input");
  m->callback([values] { mean(*values); });

  auto* w = stats->add_subcommand("wilson",
                                  "Wilson's 95% score interval of SUCCESSES out of TRIALS: "
                                  "{\"trials\", \"successes\", \"rate\", \"ci95\"}");
  auto successes = std::make_shared<std::string>();
  auto trials = std::make_shared<std::string>();
  w->add_option("successes", *successes, "Trials that succeeded")->required();
  w->add_option("trials", *trials, "Trials in all")->required();
  w->callback([successes, trials] {
    const long k = count(*successes, "SUCCESSES");
    const long n = count(*trials, "TRIALS");
    if (k > n)
      throw InputError("the command line", "SUCCESSES", "at most TRIALS (" + *trials + ")",
                       *successes);
    nlohmann::ordered_json out{{"trials", n},
                               {"successes", k},
                               {"rate", n == 0 ? nlohmann::ordered_json(nullptr)
                                               : nlohmann::ordered_json(double(k) / double(n))},
                               {"ci95", interval(wilson_interval(k, n))}};
    std::cout << out.dump() << "\n";
  });

  auto* t = stats->add_subcommand(
      "t-quantile",
      "The P-quantile of Student's t with DF degrees of freedom: {\"p\", \"df\", \"t\"}");
  auto df = std::make_shared<std::string>();
  auto p = std::make_shared<std::string>("0.975");
  t->add_option("df", *df, "Degrees of freedom (> 0)")->required();
  t->add_option("--p", *p, "The probability, 0 < P < 1")->capture_default_str();
  t->callback([df, p] {
    const double d = number(*df, "DF");
    const double q = number(*p, "--p");
    if (d <= 0) throw InputError("the command line", "DF", "a number > 0", *df);
    if (q <= 0 || q >= 1) throw InputError("the command line", "--p", "0 < P < 1", *p);
    const nlohmann::ordered_json out{{"p", q}, {"df", d}, {"t", student_t_quantile(q, d)}};
    std::cout << out.dump() << "\n";
  });
}

}  // namespace laylearn::cli
