#include "eval/command_evaluator.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>

#include "eval/robot_process.hpp"
#include "core/format.hpp"

namespace laylearn {
namespace {

// One failed attempt of one robot; the robot is started again.
class RobotFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string excerpt(const std::string& line) {
  constexpr std::size_t kMax = 120;
  return "'" + (line.size() > kMax ? line.substr(0, kMax) + "..." : line) + "'";
}

RobotProcess::Clock::time_point after(double seconds) {
  return RobotProcess::Clock::now() + std::chrono::duration_cast<RobotProcess::Clock::duration>(
                                          std::chrono::duration<double>(seconds));
}

std::string seconds_text(double s) { return fmt_trimmed(s, 6); }

}  // namespace

struct CommandEvaluator::Slot {
  int index = 0;  // 1-based, for messages
  std::string name;
  std::unique_ptr<RobotProcess> process;
  std::string label() const {
    return "robot " + std::to_string(index) + (name.empty() ? "" : " ('" + name + "')");
  }
};

struct CommandEvaluator::Batch {
  std::span<const EvalJob> jobs;
  const JobTrialCallback* on_trial = nullptr;
  std::vector<EvalResult> results;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex m;  // serialises on_trial and guards error
  std::exception_ptr error;
  void fail(std::exception_ptr e) {
    std::lock_guard lock(m);
    if (!error) error = std::move(e);
    stop.store(true);
  }
};

CommandEvaluator::CommandEvaluator(const Task& task, RemoteTask remote, int robots,
                                   CommandOptions options, std::ostream* notes)
    : task_(task), remote_(std::move(remote)), options_(std::move(options)), notes_(notes) {
  if (robots < 1) throw std::invalid_argument("CommandEvaluator needs at least one robot");
  if (options_.tries < 1) throw std::invalid_argument("CommandEvaluator needs tries >= 1");
  for (int r = 0; r < robots; ++r) {
    slots_.push_back(std::make_unique<Slot>());
    slots_.back()->index = r + 1;
  }
  // Robots start at once (a physical robot may take a while to connect); a robot that fails to
  // start is tried again like a failed evaluation.
  std::mutex m;
  std::exception_ptr error;
  std::vector<std::thread> starters;
  for (auto& slot : slots_) {
    starters.emplace_back([&, s = slot.get()] {
      std::vector<std::string> failures;
      for (int attempt = 1;; ++attempt) {
        try {
          start(*s);
          return;
        } catch (const RobotFault& f) {
          s->process.reset();
          failures.push_back(f.what());
          if (attempt >= options_.tries) {
            std::lock_guard lock(m);
            if (!error) {
              error = std::make_exception_ptr(RobotFailure(
                  s->label() + " could not be started (command: " + options_.command +
                  "): " + failures.back() + " (" + std::to_string(attempt) + " tries)"));
            }
            return;
          }
          note("laylearn: " + s->label() + ": " + f.what() + "; starting it again");
        } catch (...) {
          std::lock_guard lock(m);
          if (!error) error = std::current_exception();
          return;
        }
      }
    });
  }
  for (std::thread& t : starters) t.join();
  if (error) std::rethrow_exception(error);
}

CommandEvaluator::~CommandEvaluator() = default;

void CommandEvaluator::note(const std::string& line) {
  if (!notes_) return;
  static std::mutex m;
  std::lock_guard lock(m);
  *notes_ << line << std::endl;
}

void CommandEvaluator::start(Slot& slot) {
  slot.process = std::make_unique<RobotProcess>(options_.command);
  const auto line = slot.process->read_line(after(options_.start_time_limit_s));
  if (!line) {
    if (slot.process->timed_out())
      throw RobotFault("said no hello within " + seconds_text(options_.start_time_limit_s) + " s");
    throw RobotFault("exited before its hello (" + slot.process->finish() + ")");
  }
  HelloMessage hello;
  try {
    hello = parse_hello(*line);
  } catch (const ProtocolError& e) {
    throw RobotFault("sent a malformed hello (" + std::string(e.what()) + "): " + excerpt(*line));
  }
  slot.name = hello.robot;
  const std::string task = remote_.name();
  if (std::find(hello.tasks.begin(), hello.tasks.end(), task) == hello.tasks.end()) {
    std::string list;
    for (const auto& t : hello.tasks) list += (list.empty() ? "" : ", ") + t;
    throw RobotFailure(slot.label() + " (command: " + options_.command + ") cannot run task '" +
                       task + "'; it runs: " + (list.empty() ? "nothing" : list));
  }
}

EvalResult CommandEvaluator::run_once(Slot& slot, const EvalJob& job) {
  static std::atomic<std::uint64_t> ids{1};
  EvaluateRequest req{ids.fetch_add(1), remote_, task_.space().to_json(job.policy), job.seed,
                      job.trials};
  RobotProcess& p = *slot.process;
  if (!p.write_line(to_line(req)))
    throw RobotFault("is gone (" + p.finish() + ") and took no request");
  const auto deadline = after(options_.evaluation_time_limit_s);
  EvalResult r;
  for (;;) {
    const auto line = p.read_line(deadline);
    if (!line) {
      if (p.timed_out()) {
        throw RobotFault("did not finish an evaluation within " +
                         seconds_text(options_.evaluation_time_limit_s) + " s (after " +
                         std::to_string(r.trials.size()) + " of " + std::to_string(job.trials) +
                         " trials)");
      }
      throw RobotFault("exited during an evaluation (" + p.finish() + ", after " +
                       std::to_string(r.trials.size()) + " of " + std::to_string(job.trials) +
                       " trials)");
    }
    RobotReply reply;
    try {
      reply = parse_reply(*line);
    } catch (const ProtocolError& e) {
      throw RobotFault("sent a malformed line (" + std::string(e.what()) + "): " + excerpt(*line));
    }
    if (reply.id != req.id) {
      throw RobotFault("answered request " + std::to_string(reply.id) + " during request " +
                       std::to_string(req.id) + ": " + excerpt(*line));
    }
    if (reply.kind == RobotReply::Kind::error)
      throw RobotFault("reported an error: " + reply.message);
    const auto have = static_cast<int>(r.trials.size());
    if (reply.kind == RobotReply::Kind::done) {
      if (have != job.trials) {
        throw RobotFault("said done after " + std::to_string(have) + " of " +
                         std::to_string(job.trials) + " trials");
      }
      break;
    }
    if (reply.trial != have || have >= job.trials) {
      throw RobotFault("sent trial " + std::to_string(reply.trial) + " where trial " +
                       std::to_string(have) + " of " + std::to_string(job.trials) + " was due");
    }
    if (const std::string why = implausible_trial(task_, reply.outcome); !why.empty())
      throw RobotFault("sent trial " + std::to_string(reply.trial) + " " + why + ": " +
                       excerpt(*line));
    r.trials.push_back(std::move(reply.outcome));
  }
  return EvalResult::of(task_, std::move(r.trials));
}

void CommandEvaluator::robot_loop(Slot& slot, Batch& batch) {
  try {
    while (!batch.stop.load()) {
      const std::size_t j = batch.next.fetch_add(1);
      if (j >= batch.jobs.size()) break;
      std::vector<std::string> failures;
      EvalResult r;
      for (int attempt = 1;; ++attempt) {
        try {
          if (!slot.process) start(slot);
          r = run_once(slot, batch.jobs[j]);
          break;
        } catch (const RobotFault& f) {
          if (slot.process) slot.process->finish(false);
          slot.process.reset();
          failures.push_back(f.what());
          if (attempt >= options_.tries) {
            std::string all;
            for (std::size_t k = 0; k < failures.size(); ++k)
              all += "; try " + std::to_string(k + 1) + ": " + failures[k];
            throw RobotFailure(slot.label() + " (command: " + options_.command +
                               ") failed one evaluation " + std::to_string(attempt) + " times" +
                               all);
          }
          note("laylearn: " + slot.label() + " " + f.what() +
               "; starting it again to rerun its evaluation (try " + std::to_string(attempt + 1) +
               " of " + std::to_string(options_.tries) + ")");
        }
      }
      // Only a complete evaluation reaches the trial log: a retried attempt leaves no trace.
      std::lock_guard lock(batch.m);
      if (*batch.on_trial) {
        for (std::size_t k = 0; k < r.trials.size(); ++k)
          (*batch.on_trial)(j, static_cast<int>(k), r.trials[k]);
      }
      batch.results[j] = std::move(r);
    }
  } catch (...) {
    batch.fail(std::current_exception());
  }
}

std::vector<EvalResult> CommandEvaluator::evaluate(std::span<const EvalJob> jobs,
                                                   const JobTrialCallback& on_trial) {
  Batch batch;
  batch.jobs = jobs;
  batch.on_trial = &on_trial;
  batch.results.resize(jobs.size());
  std::vector<std::thread> threads;
  const std::size_t n = std::min(slots_.size(), jobs.size());
  for (std::size_t r = 1; r < n; ++r)
    threads.emplace_back(&CommandEvaluator::robot_loop, this, std::ref(*slots_[r]),
                         std::ref(batch));
  if (n > 0) robot_loop(*slots_[0], batch);
  for (std::thread& t : threads) t.join();
  if (batch.error) std::rethrow_exception(batch.error);
  return std::move(batch.results);
}

}  // namespace laylearn
