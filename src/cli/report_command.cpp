// laylearn report DIR [--replay TRACE.jsonl... [--trials LIST]]
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "report/replay.hpp"
#include "report/report.hpp"

namespace laylearn::cli {

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report",
      "Write report.md, report.json and the learning-curve plots of a run or stack directory; "
      "with --replay, the trial replay page (docs/report.md)");
  struct Options {
    std::string dir;
    std::vector<std::string> replay;
    std::optional<std::string> trials;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("DIR", opt->dir, "A directory written by `laylearn run` or `laylearn learn`")
      ->required();
  cmd->add_option("--replay", opt->replay, "Acquisition trace files (JSONL) to replay");
  cmd->add_option("--trials", opt->trials,
                  "The trials to replay, e.g. 0,3,5-7 (default: all, "
                  "up to 24)");
  cmd->callback([opt] {
    std::optional<std::vector<long>> trials;
    if (opt->trials) {
      if (opt->replay.empty()) {
        throw InputError("", "--trials", "--replay TRACE.jsonl with it", "--trials alone");
      }
      trials = parse_trial_list(*opt->trials);
    }
    std::filesystem::path replay_file;
    if (!opt->replay.empty()) {
      // Checked (and written) before the report, so bad traces change nothing else.
      std::vector<std::filesystem::path> traces(opt->replay.begin(), opt->replay.end());
      replay_file = std::filesystem::path(opt->dir) / "replay.html";
      if (!std::filesystem::is_directory(opt->dir)) {
        throw InputError(opt->dir, "DIR", "a run directory", "no such directory");
      }
      const std::size_t n =
          write_replay(traces, trials, replay_file, traces.front().filename().string());
      std::cerr << "replay of " << n << " trial(s): " << replay_file.string() << "\n";
    }
    const ReportFiles r = write_report(opt->dir, std::cerr);
    for (const auto& p : r.plots) std::cerr << "plot: " << p.string() << "\n";
    std::cout << "report: " << r.markdown.string() << std::endl;
  });
}

}  // namespace laylearn::cli
