// live.html (docs/report.md, "Live view"): one self-contained page a running `learn`, `run`,
// `reproduce` or `compare` rewrites after every iteration, to open in a browser while the run
// goes on: where each run is (iterations, trials, robot time, ETA), its learning curve so far
// (an inline SVG, no gnuplot), its current base policy, the latest traced trial as the 2D replay,
// and the warnings so far. It reloads itself while the run is going and stops once it is not.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "report/run_reader.hpp"

namespace laylearn {

// Where one learning run is, as its progress line says it.
struct LiveProgress {
  std::int64_t iterations = 0;
  std::optional<std::int64_t> iterations_budget;
  std::int64_t trials = 0;
  std::optional<std::int64_t> trials_planned;  // learning trials, final ones apart
  std::int64_t final_trials = 0;
  double robot_seconds = 0, elapsed_seconds = 0;
  std::optional<double> eta_seconds;
  std::optional<double> best_score;
};

struct LiveParameter {
  std::string name, unit;
  double initial = 0, base = 0;
};

// The latest traced trial of a run (the live trace): one trial of the current base policy on a
// seed of its own, never logged nor told to the learner.
struct LiveTrace {
  nlohmann::json replay;  // replay_data(...) of the trial
  std::int64_t after_iteration = 0;
  double robot_seconds = 0;              // of this trial
  std::int64_t traced = 0;               // traced trials so far in this run
  double traced_robot_seconds = 0;       // their robot time, apart from the run's
  double value = 0;                      // the trial's value (score unit)
};

struct LiveSection {
  std::string title;   // the layer's name, or "cmaes seed 2" in a comparison
  std::string status;  // "pending", "running" or "finished"
  std::optional<LayerReport> layer;    // read from its run directory: the curve, units
  std::optional<LiveProgress> progress;
  std::vector<LiveParameter> base;     // in the space's order
  std::optional<LiveTrace> trace;
  std::string trace_note;              // why there is no trace, when there is none
};

struct LivePage {
  std::string title;
  enum class State { running, finished, stopped } state = State::running;
  std::string updated;      // when the page was written, wall clock (the reader's reference)
  std::string stop_reason;  // for State::stopped
  std::string note;         // one line under the title (e.g. what runs after learning)
  int refresh_seconds = 5;
  std::vector<LiveSection> sections;
  std::vector<std::string> warnings;  // in the order they happened
};

// The whole page. It loads nothing (script, style, SVG and the replay all inline) and works
// from file://.
std::string live_page_html(const LivePage& page);

}  // namespace laylearn
