#include "cli/shared_options.hpp"

#include <charconv>

#include "cli/backend_options.hpp"

namespace laylearn::cli {

CLI::Validator seed_range() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::int64_t v = 0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || v < 0)
          return "expected a whole number from 0 to 9223372036854775807 (as a config's seed), "
                 "found '" +
                 text.substr(0, 40) + "'";
        return "";
      },
      "SEED");
}

CLI::Range robots_range() { return CLI::Range(1, kMaxRobots); }

void add_run_flags(CLI::App& cmd, RunFlags& into, const RunFlagsHelp& help) {
  cmd.add_option("--out", into.out, help.out)->required();
  if (!help.seed.empty()) add_seed_option(cmd, into.seed, help.seed);
  add_robots_option(cmd, into.robots, help.robots);
  cmd.add_flag("--resume", into.resume, "Continue the interrupted " + help.kept + " in --out");
  add_backend_options(cmd, into.backend);
}

}  // namespace laylearn::cli
