// The run wrappers: what `laylearn learn` and `laylearn run` call (runs/learning_run.hpp,
// layered/stack.hpp, report/report.hpp), with the GIL released while they work.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <ostream>
#include <streambuf>
#include <string>

#include "bindings.hpp"
#include "convert.hpp"
#include "core/errors.hpp"
#include "runs/learning_observer.hpp"
#include "runs/learning_run.hpp"
#include "layered/stack.hpp"
#include "python_task.hpp"
#include "report/report.hpp"
#include "reproduce/plan.hpp"
#include "reproduce/reproduction.hpp"

namespace laylearn::python {
namespace {

// Progress lines: dropped, written to the process's stderr, or handed whole to a Python callable
// (with the GIL taken for each line).
class LineSink final : public std::streambuf {
 public:
  explicit LineSink(py::object target) : target_(std::move(target)) {}
  ~LineSink() override {
    py::gil_scoped_acquire gil;
    target_ = py::object();
  }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = static_cast<char>(c);
    xsputn(&ch, 1);
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    std::lock_guard lock(mutex_);
    for (std::streamsize i = 0; i < n; ++i) {
      if (s[i] == '\n') {
        emit(line_);
        line_.clear();
      } else {
        line_ += s[i];
      }
    }
    return n;
  }

 private:
  void emit(const std::string& line) {
    if (target_.is_none()) return;
    if (py::isinstance<py::bool_>(target_)) {
      if (target_.cast<bool>()) std::cerr << line << std::endl;
      return;
    }
    py::gil_scoped_acquire gil;
    target_(line);  // an exception here stops the run, resumable from its last checkpoint
  }
  py::object target_;
  std::mutex mutex_;
  std::string line_;
};

// Checks what only the Python package knows of (Python tasks need in-process robots), and after
// every iteration gives Python its signals (Ctrl-C stops the run after a checkpoint) and the
// caller's callback its progress.
class PythonObserver final : public LearningObserver {
 public:
  explicit PythonObserver(py::object on_iteration) : on_iteration_(std::move(on_iteration)) {}
  ~PythonObserver() override {
    py::gil_scoped_acquire gil;
    on_iteration_ = py::object();
  }
  void check(std::span<const LearnConfig* const> runs) override {
    for (const LearnConfig* c : runs) {
      const std::string task = c->task.get_string("name", "");
      if (is_python_task(task) && c->backend.kind != BackendKind::threads) {
        throw InputError(c->file.string(), c->layer.empty() ? "backend" : c->layer + ": backend",
                         "the threads backend for the Python task '" + task +
                             "' (its robots are threads of this Python process)",
                         backend_name(c->backend.kind));
      }
    }
  }
  void iterated(const LearnConfig& config, const LearningProgress& p, const Policy& base) override {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (on_iteration_.is_none()) return;
    py::dict d;
    d["dir"] = p.dir;
    d["layer"] = config.layer;
    d["iteration"] = p.iterations;
    d["trials"] = p.trials;
    d["robot_seconds"] = p.robot_seconds;
    d["best_score"] = p.best_score ? py::object(py::float_(*p.best_score)) : py::none();
    d["base"] = from_json(config.space.to_json(base));
    on_iteration_(d);
  }

 private:
  py::object on_iteration_;
};

std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The command backend's default robot is the running program's `robot serve`; the running
// program here is Python, so the package's laylearn program takes its place.
void fill_robot_command(BackendConfig& b, const std::string& file, const std::string& program) {
  if (b.kind != BackendKind::command || !b.command.command.empty()) return;
  if (program.empty() || !std::filesystem::exists(program)) {
    throw InputError(file, "backend.command",
                     "a robot command (robot_command=...): the default, the laylearn program's "
                     "`robot serve`, was not found beside this package",
                     program.empty() ? "no program" : program);
  }
  b.command.command = shell_quoted(program) + " robot serve";
}

BackendOverride backend_override(const std::optional<std::string>& backend,
                                 const std::optional<std::string>& robot_command) {
  BackendOverride o;
  o.backend = backend;
  o.robot_command = robot_command;
  return o;
}

}  // namespace

void bind_runs(py::module_& m) {
  m.def(
      "_learn",
      [](const std::filesystem::path& config, const std::filesystem::path& out,
         std::optional<std::uint64_t> seed, std::optional<int> robots, bool resume,
         std::optional<std::string> backend, std::optional<std::string> robot_command,
         std::optional<std::filesystem::path> gait, const py::object& progress,
         const py::object& on_iteration, const std::string& program) {
        LineSink sink(progress);
        std::ostream progress_stream(&sink);
        progress_stream.exceptions(std::ios::badbit);  // the callable's exception stops the run
        PythonObserver observer(on_iteration);
        LearnSummary s;
        {
          py::gil_scoped_release release;
          const LearnRequest request{.config = config,
                                     .out = out,
                                     .seed = seed,
                                     .robots = robots,
                                     .resume = resume,
                                     .backend = backend_override(backend, robot_command),
                                     .gait = gait};
          LearnConfig c = resolve_learn_request(request);
          fill_robot_command(c.backend, c.file.string(), program);
          const LearnConfig* runs[] = {&c};
          observer.check(runs);
          // As `laylearn learn` runs it, parts/ of a re-opening task included.
          s = run_learning(
              c, out, resume, progress_stream,
              {.pool = nullptr, .observer = &observer, .label = {}, .reopened_parts = true});
        }
        py::dict d;
        d["result_file"] = s.result_file;
        d["score"] = s.score;
        d["score_unit"] = s.score_unit;
        d["iterations"] = s.iterations;
        d["trials"] = s.trials;
        d["robot_seconds"] = s.robot_seconds;
        return d;
      },
      py::arg("config"), py::arg("out"), py::arg("seed"), py::arg("robots"), py::arg("resume"),
      py::arg("backend"), py::arg("robot_command"), py::arg("gait"), py::arg("progress"),
      py::arg("on_iteration"), py::arg("program"));

  m.def(
      "_run",
      [](const std::filesystem::path& experiment, const std::filesystem::path& out,
         std::optional<std::uint64_t> seed, std::optional<int> robots, bool resume, bool relearn,
         std::optional<std::string> backend, std::optional<std::string> robot_command,
         bool report, const py::object& progress, const py::object& on_iteration,
         const std::string& program) {
        LineSink sink(progress);
        std::ostream progress_stream(&sink);
        progress_stream.exceptions(std::ios::badbit);  // the callable's exception stops the run
        PythonObserver observer(on_iteration);
        StackSummary s;
        std::optional<ReportFiles> r;
        {
          py::gil_scoped_release release;
          Experiment e = read_experiment(StackRequest{.config = experiment,
                                                      .out = out,
                                                      .seed = seed,
                                                      .robots = robots,
                                                      .resume = resume,
                                                      .backend = backend_override(backend, robot_command)});
          for (Layer& l : e.layers) fill_robot_command(l.config.backend, e.file.string(), program);
          s = run_stack(e, out, StackResume{.resume = resume, .relearn_stale = relearn},
                        progress_stream, &observer);
          if (report) r = write_report(s.dir, progress_stream);
        }
        py::dict d;
        d["dir"] = s.dir;
        py::list layers;
        for (const StackLayerSummary& l : s.layers) {
          py::dict ld;
          ld["name"] = l.name;
          ld["result_file"] = l.result_file;
          ld["result_sha256"] = l.result_sha256;
          ld["learned_now"] = l.learned_now;
          layers.append(ld);
        }
        d["layers"] = layers;
        if (r) {
          py::dict rd;
          rd["markdown"] = r->markdown;
          rd["json"] = r->json;
          rd["plots"] = r->plots;
          rd["replays"] = r->replays;
          rd["warnings"] = r->warnings;
          d["report"] = rd;
        } else {
          d["report"] = py::none();
        }
        return d;
      },
      py::arg("experiment"), py::arg("out"), py::arg("seed"), py::arg("robots"), py::arg("resume"),
      py::arg("relearn"), py::arg("backend"), py::arg("robot_command"), py::arg("report"),
      py::arg("progress"), py::arg("on_iteration"), py::arg("program"));

  m.def(
      "_reproduce",
      [](const std::filesystem::path& out, const std::optional<std::filesystem::path>& plan,
         bool quick, std::optional<std::uint64_t> seed, std::optional<int> robots, bool resume,
         std::optional<std::string> backend, std::optional<std::string> robot_command,
         const py::object& progress, const py::object& on_iteration, const std::string& program) {
        if (plan && quick) throw py::value_error("plan= or quick=True, not both");
        LineSink sink(progress);
        std::ostream progress_stream(&sink);
        progress_stream.exceptions(std::ios::badbit);  // the callable's exception stops the run
        PythonObserver observer(on_iteration);
        ReproduceSummary s;
        {
          py::gil_scoped_release release;
          ReproduceRequest r;
          r.plan = plan ? *plan : (quick ? quick_plan_path() : full_plan_path());
          r.out = out;
          r.seed = seed;
          r.robots = robots;
          r.resume = resume;
          r.backend = backend_override(backend, robot_command);
          // The command backend's default robot, as for learn and run: this package's program.
          if (!r.backend.robot_command) {
            bool needs = r.backend.backend && *r.backend.backend == "command";
            if (!r.backend.backend) {
              for (const Layer& l : read_reproduce_plan(r.plan, seed, robots).experiment.layers) {
                needs = needs || (l.config.backend.kind == BackendKind::command &&
                                  l.config.backend.command.command.empty());
              }
            }
            if (needs) {
              BackendConfig b;
              b.kind = BackendKind::command;
              fill_robot_command(b, r.plan.string(), program);
              r.backend.robot_command = b.command.command;
            }
          }
          s = run_reproduction(r, progress_stream, &observer);
        }
        py::dict d;
        d["dir"] = s.dir;
        d["report"] = s.report;
        return d;
      },
      py::arg("out"), py::arg("plan"), py::arg("quick"), py::arg("seed"), py::arg("robots"),
      py::arg("resume"), py::arg("backend"), py::arg("robot_command"), py::arg("progress"),
      py::arg("on_iteration"), py::arg("program"));

  m.def(
      "_write_report",
      [](const std::filesystem::path& dir, const py::object& progress) {
        LineSink sink(progress);
        std::ostream progress_stream(&sink);
        progress_stream.exceptions(std::ios::badbit);  // the callable's exception stops the run
        ReportFiles r;
        {
          py::gil_scoped_release release;
          r = write_report(dir, progress_stream);
        }
        py::dict rd;
        rd["markdown"] = r.markdown;
        rd["json"] = r.json;
        rd["plots"] = r.plots;
        rd["replays"] = r.replays;
        rd["warnings"] = r.warnings;
        return rd;
      },
      py::arg("dir"), py::arg("progress"));
}

}  // namespace laylearn::python
