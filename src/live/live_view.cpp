#include "live/live_view.hpp"

#include <ctime>
#include <exception>
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "eval/backend.hpp"
#include "live/live_trace.hpp"
#include "report/run_reader.hpp"

namespace laylearn {
namespace fs = std::filesystem;

struct LiveView::Run {
  fs::path dir;
  LiveSection section;
  std::unique_ptr<LiveTracer> tracer;
};

namespace {

fs::path normal(const fs::path& p) { return fs::absolute(p).lexically_normal(); }

LiveProgress live_progress(const LearningProgress& p) {
  return {.iterations = p.iterations,
          .iterations_budget = p.iterations_budget,
          .trials = p.trials,
          .trials_planned = p.trials_planned,
          .final_trials = p.final_trials,
          .robot_seconds = p.robot_seconds,
          .elapsed_seconds = p.elapsed_seconds,
          .eta_seconds = p.eta_seconds,
          .best_score = p.best_score};
}

std::string layer_of(const LearnConfig* c, std::size_t runs) {
  return runs > 1 ? " (layer or run '" + c->layer + "')" : "";
}

}  // namespace

std::string live_clock_text() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[64];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &local);
  return text;
}

LiveView::LiveView(LiveViewOptions options) : options_(std::move(options)) {
  for (const LiveRun& r : options_.runs) {
    auto run = std::make_unique<Run>();
    run->dir = normal(r.dir);
    run->section.title = r.title;
    run->section.status = "pending";
    runs_.push_back(std::move(run));
  }
}

LiveView::~LiveView() = default;

void LiveView::check(std::span<const LearnConfig* const> runs) {
  if (!options_.trace) return;
  std::string tasks;
  bool any = false;
  for (const LearnConfig* c : runs) {
    if (c->backend.kind != BackendKind::threads) {
      throw InputError("", "--live-trace",
                       "the threads backend (the traced trial runs on a robot in this process)",
                       "the " + backend_name(c->backend.kind) + " backend" +
                           layer_of(c, runs.size()));
    }
    const std::string task = c->task.at("name").as_string();
    any = any || task_records_traces(c->task);
    if (tasks.find("'" + task + "'") == std::string::npos) tasks += (tasks.empty() ? "" : ", ") + ("'" + task + "'");
  }
  if (!any) {
    throw InputError("", "--live-trace",
                     "a task that records traces (ball_acquisition, gait_traversal)",
                     "task " + tasks);
  }
}

LiveView::Run& LiveView::run_for(const LearnConfig& config, const LearningProgress& p) {
  const fs::path dir = normal(p.dir);
  for (auto& r : runs_) {
    if (r->dir == dir) return *r;
  }
  auto run = std::make_unique<Run>();
  run->dir = dir;
  run->section.title = config.layer;
  runs_.push_back(std::move(run));
  return *runs_.back();
}

void LiveView::update(const LearnConfig& config, const LearningProgress& p, const Policy& base,
                      const std::string& status) {
  Run* run = nullptr;
  std::string title;
  {
    const std::lock_guard<std::mutex> guard(mutex_);
    run = &run_for(config, p);  // runs_ holds pointers: the Run stays where it is
    title = run->section.title;
  }
  // Outside the lock, so that layers learning at the same time never wait for each other's
  // reading or traced trial: only this run's thread touches its files and its tracer. The curve
  // is the report's, from the files the run has just made whole.
  std::optional<LayerReport> layer;
  std::string read_error;
  try {
    layer = read_layer(run->dir, title, status);
  } catch (const std::exception& e) {
    read_error = "warning: live page: " + run->dir.string() + " not read: " + e.what();
  }
  std::optional<LiveTrace> trace;
  std::string note;
  if (options_.trace && status != "finished") {
    const std::string task = config.task.at("name").as_string();
    if (!task_records_traces(config.task)) {
      note = "no live trace: task " + task + " records no traces" +
             (config.task.has("reopen") ? " (it re-opens lower parameters)" : "");
    } else if (p.iterations > 0) {
      if (!run->tracer) run->tracer = std::make_unique<LiveTracer>(config);
      trace = run->tracer->run(base, p.iterations, run->dir / "live-trace.jsonl");
    } else {
      note = "the live trace follows each iteration";
    }
  }
  const std::lock_guard<std::mutex> guard(mutex_);
  LiveSection& s = run->section;
  s.status = status;
  s.progress = live_progress(p);
  s.base.clear();
  for (std::size_t i = 0; i < config.space.size(); ++i) {
    s.base.push_back({config.space[i].name, config.space[i].unit, config.space[i].initial,
                      base[static_cast<Eigen::Index>(i)]});
  }
  if (layer) s.layer = std::move(layer);
  if (!read_error.empty()) warnings_.push_back(read_error);
  if (trace) s.trace = std::move(trace);
  if (!note.empty()) s.trace_note = note;
  if (!begun_) {
    std::cerr << "live view: " << normal(options_.page).string()
              << " (open it in a browser; it reloads itself while the run goes on)" << std::endl;
  }
  begun_ = true;
  write_page();
}

void LiveView::started(const LearnConfig& config, const LearningProgress& p, const Policy& base) {
  update(config, p, base, "running");
}
void LiveView::iterated(const LearnConfig& config, const LearningProgress& p,
                        const Policy& base) {
  update(config, p, base, "running");
}
void LiveView::finished(const LearnConfig& config, const LearningProgress& p,
                        const Policy& learned) {
  update(config, p, learned, "finished");
}

void LiveView::warning(const std::string& line) {
  const std::lock_guard<std::mutex> guard(mutex_);
  warnings_.push_back(line);
  if (begun_) write_page();
}

void LiveView::finish() {
  const std::lock_guard<std::mutex> guard(mutex_);
  state_ = LivePage::State::finished;
  if (begun_) write_page();
}

void LiveView::stop(const std::string& reason) {
  const std::lock_guard<std::mutex> guard(mutex_);
  state_ = LivePage::State::stopped;
  stop_reason_ = reason;
  if (begun_) write_page();
}

void LiveView::write_page() {
  LivePage page{.title = options_.title,
                .state = state_,
                .updated = live_clock_text(),
                .stop_reason = stop_reason_,
                .note = options_.note,
                .refresh_seconds = options_.refresh_seconds,
                .sections = {},
                .warnings = warnings_};
  for (const auto& r : runs_) page.sections.push_back(r->section);
  try {
    write_file_atomically(options_.page, live_page_html(page));
  } catch (const std::exception& e) {
    // The page is for watching: a page that cannot be written never stops the learning, but the
    // user hears of it once.
    if (!write_failed_) std::cerr << "warning: live page not written: " << e.what() << std::endl;
    write_failed_ = true;
  }
}

LiveProgressStream::LiveProgressStream(std::ostream& sink, LiveView& view)
    : std::ostream(&buffer_), buffer_(sink, view) {}

LiveProgressStream::~LiveProgressStream() { flush(); }

LiveProgressStream::Buffer::int_type LiveProgressStream::Buffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
  const char ch = traits_type::to_char_type(c);
  sink_.put(ch);
  if (ch != '\n') {
    line_ += ch;
    return c;
  }
  sink_.flush();
  if (line_.find("warning: ") != std::string::npos) view_.warning(line_);
  line_.clear();
  return c;
}

int LiveProgressStream::Buffer::sync() {
  sink_.flush();
  return 0;
}

}  // namespace laylearn
