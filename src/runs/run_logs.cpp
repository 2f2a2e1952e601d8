#include "runs/run_logs.hpp"

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "core/run_log_records.hpp"

namespace laylearn {
namespace {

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

}  // namespace

IterationLogTotals read_iteration_log(std::string_view text, const std::string& file) {
  IterationLogTotals t;
  for_each_line(text, file, [&](std::string_view line, std::int64_t n) {
    const IterationRecord r = IterationRecord::parse(line, file + ":" + std::to_string(n));
    if (r.iteration != t.iterations) {
      bad_line(file, n, "iteration " + std::to_string(t.iterations),
               "a line that is not it (the log does not match the checkpoint)");
    }
    for (const LoggedPolicy& p : r.policies) {
      if (!t.best_score || p.score > *t.best_score) t.best_score = p.score;
    }
    t.trials += r.trials();
    r.add_robot_seconds(t.robot_seconds);
    t.last_next_base = r.next_base;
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
    const TrialRecord r = TrialRecord::parse(line, file + ":" + std::to_string(n));
    if (r.final() || *r.iteration < 0 || *r.iteration >= iterations) {
      bad_line(
          file, n,
          "a trial of one of the " + std::to_string(iterations) +
              " iterations the checkpoint records",
          "iteration " + (r.final() ? std::string("\"final\"") : std::to_string(*r.iteration)));
    }
    ++count;
  });
  return count;
}

}  // namespace laylearn
