#include "core/config_node.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "core/excerpt.hpp"

namespace laylearn {
namespace {

// yaml-cpp keeps every key of a map, a lookup finding the first: a key given twice is refused,
// naming both lines. `path` is the key path of `node` ("" at the top).
void check_unique_keys(const YAML::Node& node, const std::string& source, const std::string& path,
                       int depth) {
  if (depth > 200) {
    throw InputError(source, excerpt(path, 160), "at most 200 levels of nesting", "more",
                     node.Mark().line);
  }
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      check_unique_keys(node[i], source, path + "[" + std::to_string(i) + "]", depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> seen;  // key -> its first line (0-based)
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) continue;  // keys() refuses these where keys are read
    const std::string& key = kv.first.Scalar();
    const std::string key_path = path.empty() ? key : path + "." + key;
    const auto [first, fresh] = seen.emplace(key, kv.first.Mark().line);
    if (!fresh) {
      throw InputError(source, excerpt(key_path, 160), "each key once in a map",
                       "it twice: on line " + std::to_string(first->second + 1) + " and line " +
                           std::to_string(kv.first.Mark().line + 1),
                       kv.first.Mark().line);
    }
    check_unique_keys(kv.second, source, key_path, depth + 1);
  }
}

}  // namespace

ConfigNode ConfigNode::parse(const std::string& text, const std::string& source) {
  auto file = std::make_shared<const std::string>(source);
  if (const std::size_t bad = first_invalid_utf8(text); bad != std::string::npos) {
    const std::string_view before = std::string_view(text).substr(0, bad);
    const auto line = static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t newline = before.rfind('\n');
    const std::size_t column = newline == std::string_view::npos ? bad + 1 : bad - newline;
    throw InputError(source, "", "UTF-8 text (YAML is Unicode)",
                     "the byte " + excerpt(text.substr(bad, 1)) + " in column " +
                         std::to_string(column) + ", which is not UTF-8",
                     line);
  }
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source, "", "valid YAML", "a syntax error: " + excerpt(e.msg), e.mark.line);
  }
  if (documents.size() > 1) {
    throw InputError(source, "", "one YAML document",
                     "a second one (from line " + std::to_string(documents[1].Mark().line + 1) +
                         "; '---' starts a document)",
                     documents[1].Mark().line);
  }
  const YAML::Node root = documents.empty() ? YAML::Node() : documents[0];
  if (!root.IsDefined() || root.IsNull()) throw InputError(source, "", "a YAML document", "nothing");
  check_unique_keys(root, source, "", 0);
  return ConfigNode(root, file, "");
}

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "a readable file", "no such file or no permission");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "a readable file", "a read error");
  return parse(text.str(), path);
}

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

std::string ConfigNode::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int ConfigNode::line() const {
  if (!node_.IsDefined()) return -1;
  return node_.Mark().line;
}

std::string ConfigNode::describe() const {
  if (!node_.IsDefined()) return "nothing (the key is missing)";
  switch (node_.Type()) {
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: {
      const std::string& text = node_.Scalar();
      if (quotes_whole(text)) return "'" + text + "'";
      // A long or multi-line scalar (a file YAML read as one string): its start and where it is.
      return "'" + excerpt(text) + "' (" + std::to_string(text.size()) + " bytes, from line " +
             std::to_string(node_.Mark().line + 1) + ", column " +
             std::to_string(node_.Mark().column + 1) + ")";
    }
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "an undefined value";
  }
}

void ConfigNode::fail(const std::string& expected) const { fail(expected, describe()); }

void ConfigNode::fail(const std::string& expected, const std::string& found) const {
  throw InputError(*file_, path_, expected, found, line());
}

void ConfigNode::expect_map() const {
  if (!node_.IsMap()) fail("a map of keys to values");
}

bool ConfigNode::has(std::string_view key) const {
  return node_.IsMap() && node_[std::string(key)].IsDefined();
}

ConfigNode ConfigNode::at(std::string_view key) const {
  expect_map();
  YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) {
    throw InputError(*file_, child_path(key), "a value", "nothing (the key is missing)", line());
  }
  return ConfigNode(child, file_, child_path(key));
}

std::optional<ConfigNode> ConfigNode::get(std::string_view key) const {
  expect_map();
  YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) return std::nullopt;
  return ConfigNode(child, file_, child_path(key));
}

ConfigNode& ConfigNode::operator=(const ConfigNode& other) {
  if (this == &other) return *this;
  node_.reset(other.node_);
  file_ = other.file_;
  path_ = other.path_;
  return *this;
}

std::vector<ConfigNode> ConfigNode::items() const {
  if (!node_.IsSequence()) fail("a list");
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  expect_map();
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) {
      ConfigNode(kv.first, file_, path_).fail("a plain key", "a key that is not a string");
    }
    out.push_back(kv.first.Scalar());
  }
  return out;
}

void ConfigNode::check_keys(const std::vector<std::string>& allowed) const {
  expect_map();
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (const auto& a : allowed) known = known || (a == key);
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(*file_, child_path(excerpt(key)), "one of the keys {" + list + "}",
                       "the unknown key '" + excerpt(key) + "'", kv.first.Mark().line);
    }
  }
}

// A quoted scalar ('3', "true") is a string, never converted (docs/configs.md): yaml-cpp tags it
// "!" where a plain one is "?" (nodes made in code have no tag).
static bool quoted(const YAML::Node& n) { return n.Tag() == "!"; }

double ConfigNode::as_double() const {
  if (!node_.IsScalar()) fail("a number");
  if (quoted(node_)) fail("a number (unquoted: a quoted scalar is a string)");
  double v = 0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("a number");
  }
  // yaml-cpp reads ".nan" and ".inf"; neither is a usable parameter value.
  if (!std::isfinite(v)) fail("a finite number");
  return v;
}

std::int64_t ConfigNode::as_int() const {
  if (!node_.IsScalar()) fail("a whole number");
  if (quoted(node_)) fail("a whole number (unquoted: a quoted scalar is a string)");
  try {
    return node_.as<std::int64_t>();
  } catch (const YAML::Exception&) {
    fail("a whole number");
  }
}

std::string ConfigNode::as_string() const {
  if (!node_.IsScalar()) fail("a string");
  return node_.Scalar();
}

std::filesystem::path ConfigNode::as_path(const std::filesystem::path& dir) const {
  const std::filesystem::path p(as_string());
  return p.is_absolute() ? p : dir / p;
}

std::filesystem::path ConfigNode::as_existing_file(const std::filesystem::path& dir,
                                                   const std::string& expected) const {
  std::filesystem::path p = as_path(dir);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    fail(expected, "'" + excerpt(p.string(), 300) + "', which does not exist");
  return p;
}

bool ConfigNode::as_bool() const {
  if (!node_.IsScalar()) fail("true or false");
  if (quoted(node_)) fail("true or false (unquoted: a quoted scalar is a string)");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("true or false");
  }
}

double ConfigNode::get_double(std::string_view key, double fallback) const {
  auto n = get(key);
  return n ? n->as_double() : fallback;
}
std::int64_t ConfigNode::get_int(std::string_view key, std::int64_t fallback) const {
  auto n = get(key);
  return n ? n->as_int() : fallback;
}
std::string ConfigNode::get_string(std::string_view key, const std::string& fallback) const {
  auto n = get(key);
  return n ? n->as_string() : fallback;
}
bool ConfigNode::get_bool(std::string_view key, bool fallback) const {
  auto n = get(key);
  return n ? n->as_bool() : fallback;
}

}  // namespace laylearn
