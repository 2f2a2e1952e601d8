// The --seed and --robots options of the commands. --seed is checked like a config's `seed:` (a whole number from 0 to
// 2^63 - 1) before CLI11 converts it: "-1" or "18446744073709551616" are refused, not wrapped
// or saturated.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <string>

#include "eval/backend.hpp"  // kMaxRobots

namespace laylearn::cli {

inline CLI::Validator seed_range() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::int64_t v = 0;
        const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || v < 0)
          return "expected a whole number from 0 to 9223372036854775807 (as a config's seed), "
                 "found '" + text.substr(0, 40) + "'";
        return "";
      },
      "SEED");
}

// The --robots range of every command: 1 to 1024 robots (threads or robot processes), as a
// config's `robots:` (docs/configs.md).
inline CLI::Range robots_range() { return CLI::Range(1, kMaxRobots); }

}  // namespace laylearn::cli
