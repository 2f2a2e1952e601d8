#include <iostream>

#include "cli/commands.hpp"
#include "cli/version.hpp"

namespace laylearn::cli {

void add_version_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the program's version");
  cmd->callback([] { std::cout << "laylearn " << kVersion << "\n"; });
}

}  // namespace laylearn::cli
