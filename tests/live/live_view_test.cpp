#include "live/live_view.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "../layered/run_fixture.hpp"
#include "core/errors.hpp"
#include "core/policy_file.hpp"
#include "runs/learn_config.hpp"
#include "runs/learning_run.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

const char* kConfig = R"(layer: q
seed: 7
task: {name: noisy_quadratic, optimum: {x: 3, y: -1}, noise_sd: 1, seconds_per_trial: 2}
space:
  - {name: x, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -1, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 5, include_base: true}
trials_per_policy: 3
budget: {iterations: 5}
final_trials: 4
)";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string g4(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

// Hands every call on to the view and keeps the page as it was right after each one.
class PageRecorder final : public LearningObserver {
 public:
  PageRecorder(LiveView& view, fs::path page, std::optional<std::int64_t> fail_after = {})
      : view_(view), page_(std::move(page)), fail_after_(fail_after) {}
  void check(std::span<const LearnConfig* const> runs) override { view_.check(runs); }
  void started(const LearnConfig& c, const LearningProgress& p, const Policy& b) override {
    view_.started(c, p, b);
    pages.push_back(read_file(page_));
  }
  void iterated(const LearnConfig& c, const LearningProgress& p, const Policy& b) override {
    view_.iterated(c, p, b);
    pages.push_back(read_file(page_));
    // A crash right after a checkpoint, as a kill there would leave the run.
    if (fail_after_ && p.iterations == *fail_after_) throw std::runtime_error("killed");
  }
  void finished(const LearnConfig& c, const LearningProgress& p, const Policy& l) override {
    view_.finished(c, p, l);
    pages.push_back(read_file(page_));
  }
  std::vector<std::string> pages;

 private:
  LiveView& view_;
  fs::path page_;
  std::optional<std::int64_t> fail_after_;
};

class LiveViewRun : public testing::TempDirTest {
 protected:
  LearnSummary learn(const fs::path& out, LearningObserver* observer, bool resume = false) {
    LearnRequest request;
    request.config = write("config.yaml", kConfig);
    request.out = out;
    request.resume = resume;
    std::ostringstream progress;
    LearnSummary s = run_learning(request, progress, observer);
    progress_ = progress.str();
    return s;
  }
  LiveViewOptions options(const fs::path& out, bool trace = false) {
    return {.page = out / "live.html",
            .title = "a test run",
            .note = {},
            .runs = {},
            .trace = trace,
            .refresh_seconds = 7};
  }
  // The checkpoint less what depends on the wall clock (timings.jsonl's prefix, and so its own
  // digest): everything the resume relies on.
  static nlohmann::json checkpoint_state(const fs::path& dir) {
    nlohmann::json j = nlohmann::json::parse(read(dir / "checkpoint.json"));
    for (const char* k : {"timings_bytes", "timings_sha256", "sha256"}) j.erase(k);
    return j;
  }
  static void expect_same_run(const fs::path& a, const fs::path& b) {
    for (const char* f : {"config.yaml", "iterations.jsonl", "trials.jsonl", "result.yaml"}) {
      EXPECT_EQ(read(a / f), read(b / f)) << f;
    }
    EXPECT_EQ(checkpoint_state(a), checkpoint_state(b));
  }
  std::string progress_;
};

TEST_F(LiveViewRun, ThePageFollowsEveryIterationAndSaysFinishedAtTheEnd) {
  const fs::path out = dir_ / "run";
  LiveView view(options(out));
  PageRecorder recorder(view, out / "live.html");
  const LearnSummary s = learn(out, &recorder);
  view.finish();

  // The start, five iterations, the result.
  ASSERT_EQ(recorder.pages.size(), 7u);
  for (std::size_t k = 1; k <= 5; ++k) {
    const std::string& page = recorder.pages[k];
    SCOPED_TRACE("after iteration " + std::to_string(k));
    EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_EQ(page.substr(page.size() - 8), "</html>\n");
    EXPECT_NE(page.find("<meta http-equiv=\"refresh\" content=\"7\">"), std::string::npos);
    EXPECT_NE(page.find("running, last updated "), std::string::npos);
    // One point per iteration so far, and where the run is in the table.
    EXPECT_EQ(count(page, "<circle"), k) << page;
    EXPECT_NE(page.find("<td class=\"n\">" + std::to_string(k) + "/5</td>"), std::string::npos);
    EXPECT_NE(page.find("<td class=\"n\">" + std::to_string(15 * k) + "/75 (+4 final)</td>"),
              std::string::npos);
    EXPECT_EQ(count(page, "<svg"), count(page, "</svg>"));
  }
  // The base policy after each iteration is the one its log line recommends next.
  std::istringstream log(read(out / "iterations.jsonl"));
  std::size_t k = 1;
  for (std::string line; std::getline(log, line); ++k) {
    const nlohmann::json next = nlohmann::json::parse(line).at("next_base");
    const std::string& page = recorder.pages[k];
    const std::size_t x = page.find("<tr><td>x</td><td>mm</td><td class=\"n\">0</td><td class=\"n\">" +
                                    g4(next.at("x").get<double>()) + "</td></tr>");
    const std::size_t y = page.find("<tr><td>y</td><td>deg</td><td class=\"n\">0</td><td class=\"n\">" +
                                    g4(next.at("y").get<double>()) + "</td></tr>");
    EXPECT_NE(x, std::string::npos) << page;
    EXPECT_NE(y, std::string::npos);
    EXPECT_LT(x, y);  // the space's order
  }
  EXPECT_EQ(k, 6u);

  const std::string last = read(out / "live.html");
  EXPECT_NE(last.find("finished "), std::string::npos);
  EXPECT_EQ(last.find("running, last updated"), std::string::npos);
  EXPECT_EQ(last.find("http-equiv"), std::string::npos);
  EXPECT_EQ(last.find("<script"), std::string::npos);
  EXPECT_NE(last.find(">learned</th>"), std::string::npos);
  // The five points and the learned policy's own.
  EXPECT_EQ(count(last, "<circle"), 6u);
  const Policy learned = read_policy_file(s.result_file.string(),
                                          read_learn_config(dir_ / "config.yaml").space);
  EXPECT_NE(last.find("<td class=\"n\">" + g4(learned[0]) + "</td></tr>"), std::string::npos);
  // Loads nothing: no address anywhere.
  EXPECT_EQ(last.find("http"), std::string::npos);
  EXPECT_EQ(last.find(" src="), std::string::npos);
}

TEST_F(LiveViewRun, TheRunsFilesAreTheSameBytesWithTheLiveViewAndWithout) {
  learn(dir_ / "plain", nullptr);
  LiveView view(options(dir_ / "live"));
  learn(dir_ / "live", &view);
  view.finish();
  ASSERT_TRUE(fs::exists(dir_ / "live" / "live.html"));
  expect_same_run(dir_ / "plain", dir_ / "live");
}

TEST_F(LiveViewRun, AResumeWithTheLiveViewEndsAsTheUninterruptedRun) {
  learn(dir_ / "plain", nullptr);
  const fs::path out = dir_ / "live";
  {
    LiveView view(options(out));
    PageRecorder crash(view, out / "live.html", 2);
    EXPECT_THROW(learn(out, &crash), std::runtime_error);
    view.stop("killed");
    const std::string page = read(out / "live.html");
    EXPECT_NE(page.find("stopped "), std::string::npos);
    EXPECT_NE(page.find("<pre>killed</pre>"), std::string::npos);
    EXPECT_EQ(page.find("http-equiv"), std::string::npos);
  }
  LiveView view(options(out));
  learn(out, &view, true);
  view.finish();
  expect_same_run(dir_ / "plain", out);
  EXPECT_NE(read(out / "live.html").find("finished "), std::string::npos);
}

TEST_F(LiveViewRun, WarningsReachTheTerminalAtOnceAndThePage) {
  const fs::path out = dir_ / "run";
  LiveView view(options(out));
  std::ostringstream terminal;
  LiveProgressStream progress(terminal, view);
  LearnRequest request;
  request.config = write("config.yaml", kConfig);
  request.out = out;
  run_learning(request, progress, &view);
  progress << "[gait] warning: a <warning> to show" << std::flush;
  EXPECT_NE(terminal.str().find("[gait] warning: a <warning> to show"), std::string::npos)
      << "a line not yet ended is on the terminal already";
  EXPECT_EQ(read(out / "live.html").find("a &lt;warning&gt; to show"), std::string::npos);
  progress << "\n";
  EXPECT_NE(read(out / "live.html").find("<li>[gait] warning: a &lt;warning&gt; to show</li>"),
            std::string::npos);
  EXPECT_NE(terminal.str().find("iteration 5/5: "), std::string::npos);
}

TEST_F(LiveViewRun, ARefusedRunLeavesNoPage) {
  const fs::path out = dir_ / "taken";
  fs::create_directories(out);
  write("taken/something", "not a run");
  LiveView view(options(out));
  EXPECT_THROW(learn(out, &view), InputError);
  view.stop("refused");
  EXPECT_FALSE(fs::exists(out / "live.html"));
}

std::string refusal(const std::string& config_text, const fs::path& dir) {
  const fs::path file = dir / "refused.yaml";
  std::ofstream(file) << config_text;
  const LearnConfig c = read_learn_config(file);
  LiveView view({.page = dir / "live.html",
                 .title = "t",
                 .note = {},
                 .runs = {},
                 .trace = true,
                 .refresh_seconds = 5});
  const LearnConfig* runs[] = {&c};
  try {
    view.check(runs);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(LiveViewRun, TheLiveTraceIsRefusedOffTheThreadsBackendAndForTasksWithoutTraces) {
  const std::string command = std::string(kConfig) + "backend: {name: command}\n";
  const std::string off_threads = refusal(command, dir_);
  EXPECT_NE(off_threads.find("--live-trace"), std::string::npos) << off_threads;
  EXPECT_NE(off_threads.find("the threads backend"), std::string::npos) << off_threads;
  EXPECT_NE(off_threads.find("the command backend"), std::string::npos) << off_threads;
  const std::string no_traces = refusal(kConfig, dir_);
  EXPECT_NE(no_traces.find("--live-trace"), std::string::npos) << no_traces;
  EXPECT_NE(no_traces.find("a task that records traces (ball_acquisition, gait_traversal)"),
            std::string::npos)
      << no_traces;
  EXPECT_NE(no_traces.find("task 'noisy_quadratic'"), std::string::npos) << no_traces;
}

}  // namespace
}  // namespace laylearn
