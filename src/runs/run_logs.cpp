#include "runs/run_logs.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"

namespace laylearn {
namespace {

using nlohmann::json;

[[noreturn]] void bad_line(const std::string& file, std::int64_t line, const std::string& expected,
                           const std::string& found) {
  throw InputError(file + ":" + std::to_string(line), "", expected, found);
}

// Calls `each(line, number)` for every line; the text must end with a newline (or be empty).
template <class Each>
void for_each_line(std::string_view text, const std::string& file, Each each) {
  std::size_t pos = 0;
  std::int64_t n = 1;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) {
      bad_line(file, n, "a whole line (the part of the log the checkpoint vouches for)",
               "a line without its newline");
    }
    each(text.substr(pos, end - pos), n);
    pos = end + 1;
    ++n;
  }
}

json parse_object(std::string_view line, const std::string& file, std::int64_t n) {
  json j = json::parse(line, nullptr, false);
  if (j.is_discarded() || !j.is_object()) bad_line(file, n, "a JSON object", "a corrupt line");
  return j;
}

// A logged number: JSON writes NaN as null.
double logged_number(const json& v, const std::string& file, std::int64_t n, const char* what) {
  if (v.is_number()) return v.get<double>();
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  bad_line(file, n, std::string("a number for ") + what, v.dump().substr(0, 80));
}

}  // namespace

IterationLogTotals read_iteration_log(std::string_view text, const std::string& file) {
  IterationLogTotals t;
  for_each_line(text, file, [&](std::string_view line, std::int64_t n) {
    const json j = parse_object(line, file, n);
    const auto it = j.find("iteration");
    if (it == j.end() || !it->is_number_integer() || it->get<std::int64_t>() != t.iterations) {
      bad_line(file, n, "iteration " + std::to_string(t.iterations),
               "a line that is not it (the log does not match the checkpoint)");
    }
    const auto policies = j.find("policies");
    if (policies == j.end() || !policies->is_array())
      bad_line(file, n, "a list 'policies'", "none");
    for (const json& p : *policies) {
      const auto trials = p.find("trials");
      const auto score = p.find("score");
      if (!p.is_object() || trials == p.end() || !trials->is_array() || score == p.end())
        bad_line(file, n, "policies with a 'score' and a list 'trials'", "one without");
      double seconds = 0;
      for (const json& trial : *trials) {
        const auto s = trial.is_object() ? trial.find("robot_seconds") : trial.end();
        if (s == trial.end()) bad_line(file, n, "trials with 'robot_seconds'", "one without");
        seconds += logged_number(*s, file, n, "robot_seconds");
      }
      t.trials += static_cast<std::int64_t>(trials->size());
      t.robot_seconds += seconds;
      const double v = logged_number(*score, file, n, "score");
      if (!t.best_score || v > *t.best_score) t.best_score = v;
    }
    const auto next = j.find("next_base");
    if (next == j.end() || !next->is_object()) bad_line(file, n, "an object 'next_base'", "none");
    t.last_next_base = *next;
    ++t.iterations;
  });
  // A NaN best score is written to the checkpoint as null, which reads back as none.
  if (t.best_score && std::isnan(*t.best_score)) t.best_score.reset();
  return t;
}

std::int64_t count_trial_lines(std::string_view text, std::int64_t iterations,
                               const std::string& file) {
  std::int64_t count = 0;
  for_each_line(text, file, [&](std::string_view line, std::int64_t n) {
    const json j = parse_object(line, file, n);
    const auto it = j.find("iteration");
    if (it == j.end() || !it->is_number_integer() || it->get<std::int64_t>() < 0 ||
        it->get<std::int64_t>() >= iterations) {
      bad_line(file, n,
               "a trial of one of the " + std::to_string(iterations) +
                   " iterations the checkpoint records",
               it == j.end() ? "none" : "iteration " + it->dump().substr(0, 40));
    }
    ++count;
  });
  return count;
}

}  // namespace laylearn
