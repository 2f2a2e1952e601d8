// Each command family adds its subcommands to the program; main() calls them in this order.
#pragma once

#include <CLI/CLI.hpp>

namespace laylearn::cli {

void add_version_command(CLI::App& app);
void add_learn_command(CLI::App& app);
void add_compare_command(CLI::App& app);
void add_robot_commands(CLI::App& app);
void add_gait_commands(CLI::App& app);
void add_run_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_robot_serve_command(CLI::App& app);  // after add_robot_commands
void add_acquisition_commands(CLI::App& app);
void add_reproduce_command(CLI::App& app);
void add_replay_commands(CLI::App& app);  // replay (the 3D page) and video
void add_evaluate_command(CLI::App& app);  // any layer's policy on fresh trials
void add_stats_command(CLI::App& app);    // the 95% intervals of core/stats.hpp

}  // namespace laylearn::cli
