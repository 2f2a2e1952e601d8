// The laylearn program: parses the command line and hands over to the rooms below.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>
#include <set>
#include <string>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/stop_request.hpp"

int main(int argc, char** argv) {
  CLI::App app{"laylearn: layered learning of robot skills (Fidelman & Stone 2004) on a simulated Sony Aibo ERS-7"};
  app.require_subcommand(1);
  laylearn::cli::add_version_command(app);
  laylearn::cli::add_learn_command(app);
  laylearn::cli::add_compare_command(app);
  laylearn::cli::add_robot_commands(app);
  laylearn::cli::add_gait_commands(app);
  laylearn::cli::add_run_command(app);
  laylearn::cli::add_report_command(app);
  laylearn::cli::add_robot_serve_command(app);
  laylearn::cli::add_acquisition_commands(app);
  laylearn::cli::add_reproduce_command(app);
  laylearn::cli::add_replay_commands(app);
  laylearn::cli::add_evaluate_command(app);
  laylearn::cli::add_stats_command(app);
  // The resumable commands stop cleanly on SIGINT, SIGTERM and SIGHUP (docs/reliability.md); the
  // others, `robot serve` among them, keep the default (a robot process is ended by its program).
  const std::string command = argc > 1 ? argv[1] : "";
  const std::set<std::string> resumable = {"learn", "run", "reproduce", "compare"};
  if (resumable.count(command) != 0) laylearn::install_stop_handlers();
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return laylearn::kExitBadInput;
  } catch (const laylearn::StopRequested& e) {
    // Only the resumable commands install the handlers, so only they get here.
    std::string again;
    bool has_resume = false;
    for (int i = 0; i < argc; ++i) {
      const std::string a = argv[i];
      has_resume = has_resume || a == "--resume";
      again += (i == 0 ? "" : " ") + a;
    }
    std::cerr << "laylearn: " << e.what() << " before the end; everything up to the last "
              << "finished iteration is kept; to continue:\n  " << again
              << (has_resume ? "" : " --resume") << "\n";
    return 128 + e.signal();
  } catch (const laylearn::InputError& e) {
    std::cerr << "laylearn: error: " << e.what() << "\n";
    return laylearn::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "laylearn: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
