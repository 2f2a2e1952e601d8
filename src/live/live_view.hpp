// The live view of a running `learn`, `run`, `reproduce` or `compare` (issue 24, item 4): a
// LearningObserver that rewrites DIR/live.html (report/live_page.hpp) after every iteration of
// every run it is told about, and, with the live trace, runs one traced trial of each new base
// policy (live_trace.hpp) to show as a replay. It sees what learning tells it and writes only
// live.html and live-trace.jsonl: the run's own files are the same bytes with it and without.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include "runs/learning_observer.hpp"
#include "report/live_page.hpp"

namespace laylearn {

struct LiveRun {
  std::filesystem::path dir;  // the run directory (a stack's layer folder)
  std::string title;          // as the page names it
};

struct LiveViewOptions {
  std::filesystem::path page;  // DIR/live.html
  std::string title;
  std::string note;            // a line under the title
  std::vector<LiveRun> runs;   // the runs to come, in order (others are added as they start)
  bool trace = false;          // --live-trace
  int refresh_seconds = 5;
};

class LiveView final : public LearningObserver {
 public:
  explicit LiveView(LiveViewOptions options);
  ~LiveView() override;
  LiveView(const LiveView&) = delete;
  LiveView& operator=(const LiveView&) = delete;

  // With the live trace: InputError (flag --live-trace) unless every run uses the threads
  // backend and at least one run's task records traces.
  void check(std::span<const LearnConfig* const> runs) override;
  void started(const LearnConfig& config, const LearningProgress& p, const Policy& base) override;
  void iterated(const LearnConfig& config, const LearningProgress& p, const Policy& base) override;
  void finished(const LearnConfig& config, const LearningProgress& p,
                const Policy& learned) override;

  // A warning line as the terminal got it: kept for the page, which is rewritten now.
  void warning(const std::string& line);
  // The command ended: the page says finished (or stopped, with why) and stops reloading.
  void finish();
  void stop(const std::string& reason);

  const std::filesystem::path& page() const { return options_.page; }

 private:
  struct Run;
  Run& run_for(const LearnConfig& config, const LearningProgress& p);
  void update(const LearnConfig& config, const LearningProgress& p, const Policy& base,
              const std::string& status);
  void write_page();  // holds mutex_

  LiveViewOptions options_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Run>> runs_;
  std::vector<std::string> warnings_;
  LivePage::State state_ = LivePage::State::running;
  std::string stop_reason_;
  // No page before the first run has set up its directory: a refused command (a directory
  // holding something else, a bad config) leaves no live.html behind.
  bool begun_ = false;
  bool write_failed_ = false;
};

// The progress stream of a command with a live view: everything written to it goes on to `sink`
// at once (each character as it comes), and each whole line holding "warning: " is also handed
// to the view (whatever wrote it: a learning run, a stack, the report, a backend).
class LiveProgressStream final : public std::ostream {
 public:
  LiveProgressStream(std::ostream& sink, LiveView& view);
  ~LiveProgressStream() override;

 private:
  class Buffer final : public std::streambuf {
   public:
    Buffer(std::ostream& sink, LiveView& view) : sink_(sink), view_(view) {}

   protected:
    int_type overflow(int_type c) override;
    int sync() override;

   private:
    std::ostream& sink_;
    LiveView& view_;
    std::string line_;
  };
  Buffer buffer_;
};

// The wall clock now as "2026-12-18 15:04:05" (local time): when the page was written.
std::string live_clock_text();

}  // namespace laylearn
