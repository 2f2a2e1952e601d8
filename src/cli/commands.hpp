// Each command family adds its subcommands to the program; main() calls them in this order.
#pragma once

#include <CLI/CLI.hpp>

namespace laylearn::cli {

void add_version_command(CLI::App& app);
void add_learn_command(CLI::App& app);
void add_robot_commands(CLI::App& app);
void add_acquisition_commands(CLI::App& app);

}  // namespace laylearn::cli
