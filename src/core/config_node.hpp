// Reading YAML input with errors that say where: file, key path, line, expected, found.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace laylearn {

// A view of one YAML node that remembers which file it came from and its key path
// ("learner.step_size", "space[3].increment"), so every accessor can fail with an InputError that
// names both. Accessors never return a silently converted value: a wrong type is an error.
class ConfigNode {
 public:
  // Loads a whole file. Missing, unreadable, empty or malformed YAML is an InputError.
  static ConfigNode load_file(const std::string& path);
  // Parses text (for tests and for input that is not a file); `source` names it in messages.
  static ConfigNode parse(const std::string& text, const std::string& source);

  ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);
  ConfigNode(const ConfigNode&) = default;
  ConfigNode(ConfigNode&&) = default;
  // Assignment rebinds this view to the other node. (A YAML::Node's own assignment writes the
  // other node into the tree this one belongs to, which a view must never do.)
  ConfigNode& operator=(const ConfigNode& other);
  ConfigNode& operator=(ConfigNode&& other) { return *this = static_cast<const ConfigNode&>(other); }
  ~ConfigNode() = default;
  // A deep copy (its own YAML memory) with the same file and key path: a node another thread
  // reads while this one is changed, or the other way round.
  ConfigNode clone() const { return ConfigNode(YAML::Clone(node_), file_, path_); }

  bool is_map() const { return node_.IsMap(); }
  bool is_list() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }

  bool has(std::string_view key) const;
  ConfigNode at(std::string_view key) const;  // required key of a map
  std::optional<ConfigNode> get(std::string_view key) const;
  std::vector<ConfigNode> items() const;            // elements of a list
  std::vector<std::string> keys() const;            // keys of a map, in file order

  double as_double() const;  // a finite number
  std::int64_t as_int() const;
  std::string as_string() const;
  bool as_bool() const;
  // A string naming a file: relative paths are taken relative to `dir`.
  std::filesystem::path as_path(const std::filesystem::path& dir) const;
  // The same, and it must name an existing regular file: otherwise fails with `expected` and
  // the resolved path as what was found.
  std::filesystem::path as_existing_file(const std::filesystem::path& dir,
                                         const std::string& expected) const;

  // Convenience: an optional key with a default.
  double get_double(std::string_view key, double fallback) const;
  std::int64_t get_int(std::string_view key, std::int64_t fallback) const;
  std::string get_string(std::string_view key, const std::string& fallback) const;
  bool get_bool(std::string_view key, bool fallback) const;

  // Fails unless this node is a map; then fails on the first key not in `allowed`.
  void expect_map() const;
  void check_keys(const std::vector<std::string>& allowed) const;

  [[noreturn]] void fail(const std::string& expected) const;  // found = what this node is
  [[noreturn]] void fail(const std::string& expected, const std::string& found) const;

  const std::string& file() const { return *file_; }
  const std::string& path() const { return path_; }
  int line() const;  // 0-based, -1 if unknown
  std::string describe() const;  // what the node is, for "found ..." parts of messages
  const YAML::Node& yaml() const { return node_; }

 private:
  std::string child_path(std::string_view key) const;
  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

}  // namespace laylearn
