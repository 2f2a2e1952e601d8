// The options several commands share, each declared and checked here once, with one range:
//   --out      the directory a run, stack, reproduction or comparison writes (required);
//   --resume   continue the interrupted one in --out;
//   --seed     a whole number from 0 to 2^63 - 1, as a config's `seed:`, checked before CLI11
//              converts it, so "-1" or "18446744073709551616" are refused, not wrapped or
//              saturated;
//   --robots   1 to kMaxRobots (1024) robots, threads or robot processes, as a config's `robots:`
//              (docs/configs.md);
// and the backend's (--backend, --robot-command, ..., backend_options.hpp). `RunFlags` is the set
// the commands that learn (learn, run, reproduce, compare) take together.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "eval/backend.hpp"

namespace laylearn::cli {

CLI::Validator seed_range();
CLI::Range robots_range();

// --seed into a std::uint64_t (with its default) or a std::optional<std::uint64_t> (unset:
// the config's seed).
template <class SeedValue>
CLI::Option* add_seed_option(CLI::App& cmd, SeedValue& seed, const std::string& help) {
  return cmd.add_option("--seed", seed, help)->check(seed_range());
}

// --robots into an int (with its default) or a std::optional<int> (unset: the config's robots).
template <class RobotsValue>
CLI::Option* add_robots_option(CLI::App& cmd, RobotsValue& robots, const std::string& help) {
  return cmd.add_option("--robots", robots, help)->check(robots_range());
}

struct RunFlags {
  std::string out;
  bool resume = false;
  std::optional<std::uint64_t> seed;
  std::optional<int> robots;
  BackendOverride backend;
};

// What the help texts say, per command.
struct RunFlagsHelp {
  std::string out;   // --out's help
  std::string kept;  // what --resume continues: "run", "stack", "reproduction", ...
  std::string seed;  // --seed's help; empty: the command has no --seed
  std::string robots = "Robots evaluating in parallel (overrides `robots`)";
};

// Adds --out (required), --seed, --robots, --resume and the backend options to `cmd`.
void add_run_flags(CLI::App& cmd, RunFlags& into, const RunFlagsHelp& help);

}  // namespace laylearn::cli
