#include <iostream>

#include "cli/commands.hpp"
#include "cli/version.hpp"
#include "core/data_dir.hpp"

namespace laylearn::cli {

void add_version_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("version", "Print the program's version and where its data is");
  cmd->callback([] {
    std::cout << "laylearn " << kVersion << "\n";
    // models/ and configs/ are read from here (core/data_dir.hpp, docs/library.md).
    std::cout << "data: " << data_dir().string() << "\n";
  });
}

}  // namespace laylearn::cli
