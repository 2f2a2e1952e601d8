// --live and --live-trace of learn, run, reproduce and compare (docs/report.md, "Live view"):
// the command's progress goes through the live view's stream, and the page says finished, or
// stopped with the error, when the command ends.
#pragma once

#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <utility>

#include "live/live_view.hpp"

namespace laylearn::cli {

struct LiveFlags {
  bool live = false, trace = false;
};

inline void add_live_flags(CLI::App* cmd, LiveFlags& f, const std::string& where) {
  cmd->add_flag("--live", f.live,
                "Write " + where +
                    "live.html after every iteration: progress, learning curves so far, the "
                    "current base policy, warnings; open it in a browser while the run goes on");
  cmd->add_flag("--live-trace", f.trace,
                "--live, and after every iteration one extra traced trial of the new base policy "
                "on a seed of its own (never logged or learned from), replayed on the page "
                "(threads backend; ball_acquisition and gait_traversal)");
}

// Runs body(progress, observer): with neither flag on std::cerr and no observer, else through a
// live view writing `options.page`.
template <class Body>
void with_live_view(const LiveFlags& flags, LiveViewOptions options, Body&& body) {
  if (!flags.live && !flags.trace) {
    body(std::cerr, static_cast<LearningObserver*>(nullptr));
    return;
  }
  options.trace = flags.trace;
  LiveView view(std::move(options));
  LiveProgressStream progress(std::cerr, view);
  try {
    body(static_cast<std::ostream&>(progress), static_cast<LearningObserver*>(&view));
  } catch (const std::exception& e) {
    progress.flush();
    view.stop(e.what());
    throw;
  }
  view.finish();
}

}  // namespace laylearn::cli
