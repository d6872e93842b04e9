#include "selfmodel/core/config.hpp"
#include "selfmodel/core/input_limits.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "config_node.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/log.hpp"

namespace selfmodel {

using namespace config_detail;

namespace {

Origin mark_origin(const YAML::Mark& m, const std::string& source) {
  Origin o;
  o.source = source;
  if (m.line >= 0) o.line = m.line + 1;
  if (m.column >= 0) o.column = m.column + 1;
  return o;
}

Node convert(const YAML::Node& y, const Origin& origin, const std::string& source) {
  Node n;
  n.origin = origin;
  switch (y.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      n.type = Node::Type::kNull;
      break;
    case YAML::NodeType::Scalar:
      n.type = Node::Type::kScalar;
      n.scalar = y.Scalar();
      n.quoted = y.Tag() == "!";  // yaml-cpp tags quoted (non-plain) scalars with "!"
      break;
    case YAML::NodeType::Sequence:
      n.type = Node::Type::kSequence;
      for (const auto& item : y) {
        const Origin o = source == "--set" ? origin : mark_origin(item.Mark(), source);
        n.items.push_back(convert(item, o, source));
      }
      break;
    case YAML::NodeType::Map:
      n.type = Node::Type::kMap;
      for (const auto& kv : y) {
        const Origin ko = source == "--set" ? origin : mark_origin(kv.first.Mark(), source);
        if (!kv.first.IsScalar())
          throw ConfigError("expected a plain key (a name), found a complex key at " +
                            ko.describe());
        const std::string key = kv.first.Scalar();
        if (const Node* prev = n.child(key))
          throw ConfigError("duplicate key '" + key + "' at " + ko.describe() +
                            " (first defined at " + prev->origin.describe() + ")");
        n.keys.push_back(key);
        n.values.push_back(convert(kv.second, ko, source));
      }
      break;
  }
  return n;
}

YAML::Node parse_yaml(std::string_view text, const std::string& source) {
  // yaml-cpp recurses per nesting level (a stack overflow on deep nesting): bound it first.
  const std::string too_deep = check_yaml_nesting(text);
  if (!too_deep.empty()) throw ConfigError(source + ": " + too_deep);
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    Origin o = mark_origin(e.mark, source);
    throw ConfigError("YAML syntax error at " + o.describe() + ": " + e.msg);
  }
}

std::string flow(const Node& n) {
  switch (n.type) {
    case Node::Type::kNull: return "null";
    case Node::Type::kScalar: return n.quoted ? quote(n.scalar) : n.scalar;
    case Node::Type::kSequence: {
      std::vector<std::string> parts;
      for (const auto& i : n.items) parts.push_back(flow(i));
      return "[" + join(parts, ", ") + "]";
    }
    case Node::Type::kMap: {
      std::vector<std::string> parts;
      for (std::size_t i = 0; i < n.keys.size(); ++i)
        parts.push_back(n.keys[i] + ": " + flow(n.values[i]));
      return "{" + join(parts, ", ") + "}";
    }
  }
  return "";
}

void dump_node(const Node& n, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  for (std::size_t i = 0; i < n.keys.size(); ++i) {
    const Node& v = n.values[i];
    if (v.type == Node::Type::kMap && !v.keys.empty()) {
      out += pad + n.keys[i] + ":\n";
      dump_node(v, indent + 2, out);
    } else {
      out += pad + n.keys[i] + ": " + flow(v) + "\n";
    }
  }
}

void collect_entries(const Node& n, const std::string& prefix, std::vector<Config::Entry>& out) {
  for (std::size_t i = 0; i < n.keys.size(); ++i) {
    const Node& v = n.values[i];
    const std::string path = join_path(prefix, n.keys[i]);
    if (v.type == Node::Type::kMap && !v.keys.empty())
      collect_entries(v, path, out);
    else
      out.push_back({path, flow(v), v.origin});
  }
}

bool valid_key_part(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

// The node at a dotted path (declared in config_node.hpp; the tree lives here).
const Node* config_detail::find(const Node& root, std::string_view path) {
  const Node* n = &root;
  for (const auto& part : split_path(path)) {
    if (n->type != Node::Type::kMap) return nullptr;
    n = n->child(part);
    if (!n) return nullptr;
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// Range, Origin, misc

bool Range::contains(double x) const {
  if (unconstrained()) return true;
  if (std::isnan(x)) return false;
  if (lo_ && (lo_open_ ? !(x > *lo_) : !(x >= *lo_))) return false;
  if (hi_ && (hi_open_ ? !(x < *hi_) : !(x <= *hi_))) return false;
  return true;
}

std::string Range::describe() const {
  if (!lo_ && !hi_) return "any";
  if (lo_ && !hi_) return (lo_open_ ? "> " : ">= ") + fmt::format("{}", *lo_);
  if (!lo_ && hi_) return (hi_open_ ? "< " : "<= ") + fmt::format("{}", *hi_);
  return fmt::format("{}{}, {}{}", lo_open_ ? "(" : "[", *lo_, *hi_, hi_open_ ? ")" : "]");
}

std::string Origin::describe() const {
  if (source == "--set") return "--set " + detail;
  if (source.empty()) return "default";
  if (line <= 0) return source;
  if (column <= 0) return source + ":" + std::to_string(line);
  return source + ":" + std::to_string(line) + ":" + std::to_string(column);
}

std::string field_kind_name(FieldRef::Kind kind) {
  using K = FieldRef::Kind;
  switch (kind) {
    case K::kDouble: return "a number";
    case K::kFloat: return "a number (single precision)";
    case K::kInt: return "an integer (32-bit)";
    case K::kInt64: return "an integer (64-bit)";
    case K::kUint64: return "a non-negative integer (64-bit)";
    case K::kBool: return "a boolean (true or false)";
    case K::kString: return "a string";
    case K::kIntList: return "a list of integers";
    case K::kDoubleList: return "a list of numbers";
    case K::kStringList: return "a list of strings";
    case K::kOptionalDouble: return "a number or null";
    case K::kEnum: return "a name";
    case K::kEnumList: return "a list of names";
  }
  return "?";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// ---------------------------------------------------------------------------------------------
// Config

Config::Config() : root_(std::make_unique<Node>()) { root_->type = Node::Type::kMap; }
Config::~Config() = default;
Config::Config(const Config& other)
    : root_(std::make_unique<Node>(*other.root_)), source_(other.source_) {}
Config& Config::operator=(const Config& other) {
  if (this != &other) {
    root_ = std::make_unique<Node>(*other.root_);
    source_ = other.source_;
  }
  return *this;
}
Config::Config(Config&&) noexcept = default;
Config& Config::operator=(Config&&) noexcept = default;

Config Config::from_string(std::string_view yaml, std::string_view source_name) {
  const std::string source(source_name);
  const YAML::Node y = parse_yaml(yaml, source);
  Origin o;
  o.source = source;
  o.line = 1;
  Node root = convert(y, o, source);
  if (root.type == Node::Type::kNull) {
    root.type = Node::Type::kMap;
  } else if (root.type != Node::Type::kMap) {
    throw ConfigError("expected a mapping of keys at the top of " + source + ", found " +
                      describe_found(root));
  }
  Config c;
  *c.root_ = std::move(root);
  c.source_ = source;
  return c;
}

Config Config::from_file(const std::filesystem::path& path) {
  return from_string(read_file(path), path.string());
}

Config Config::from_file_and_overrides(const std::filesystem::path& path,
                                       const std::vector<std::string>& overrides) {
  Config c = path.empty() ? Config() : from_file(path);
  c.set_all(overrides);
  return c;
}

void Config::set(std::string_view assignment, std::string_view origin) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos)
    throw ConfigError("--set expects key.path=value, found '" + std::string(assignment) +
                      "' (no '=')");
  const std::string_view key = trim(assignment.substr(0, eq));
  const std::string_view value = trim(assignment.substr(eq + 1));
  const auto parts = split_path(key);
  if (parts.empty())
    throw ConfigError("--set expects key.path=value, found an empty key in '" +
                      std::string(assignment) + "'");
  for (const auto& p : parts)
    if (!valid_key_part(p))
      throw ConfigError("--set '" + std::string(assignment) + "': key part '" + p +
                        "' is invalid (expected letters, digits, '_' or '-', separated by '.')");
  Origin o;
  o.source = origin.empty() ? std::string("--set") : std::string(origin);
  o.detail = std::string(assignment);
  const std::string too_deep = check_yaml_nesting(value);
  if (!too_deep.empty()) throw ConfigError("--set '" + std::string(key) + "=...': value " + too_deep);
  Node v;
  try {
    v = convert(YAML::Load(std::string(value)), o, "--set");
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set '" + std::string(assignment) + "': value is not valid YAML (" +
                      e.msg + ")");
  }
  Node* n = root_.get();
  std::string walked;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    walked = join_path(walked, parts[i]);
    Node* c = n->child(parts[i]);
    if (!c) {
      n->keys.push_back(parts[i]);
      Node section;
      section.type = Node::Type::kMap;
      section.origin = o;
      n->values.push_back(std::move(section));
      c = &n->values.back();
    } else if (c->type == Node::Type::kNull) {
      c->type = Node::Type::kMap;  // "adam:" with nothing under it is an empty section
    } else if (c->type != Node::Type::kMap) {
      throw ConfigError("--set '" + std::string(assignment) + "': '" + walked +
                        "' is not a section (it is " + describe_found(*c) + " from " +
                        c->origin.describe() + ")");
    }
    n = c;
  }
  if (Node* existing = n->child(parts.back())) {
    *existing = std::move(v);
  } else {
    n->keys.push_back(parts.back());
    n->values.push_back(std::move(v));
  }
}

void Config::set_all(const std::vector<std::string>& assignments) {
  for (const auto& a : assignments) set(a);
}

bool Config::has(std::string_view path) const { return find(*root_, path) != nullptr; }

bool Config::is_section(std::string_view path) const {
  const Node* n = find(*root_, path);
  return n && n->type == Node::Type::kMap;
}

std::vector<std::string> Config::keys(std::string_view path) const {
  const Node* n = find(*root_, path);
  if (!n || n->type == Node::Type::kNull) return {};
  if (n->type != Node::Type::kMap)
    throw ConfigError("expected a section at '" + std::string(path) + "', found " +
                      describe_found(*n) + " at " + n->origin.describe());
  return n->keys;
}

Origin Config::origin(std::string_view path) const {
  const Node* n = find(*root_, path);
  if (!n) throw ConfigError("no key '" + std::string(path) + "' in the configuration");
  return n->origin;
}

std::string Config::scalar(std::string_view path) const {
  const Node* n = find(*root_, path);
  if (!n) throw ConfigError("no key '" + std::string(path) + "' in the configuration");
  if (n->type != Node::Type::kScalar)
    throw ConfigError("expected a scalar at '" + std::string(path) + "', found " +
                      describe_found(*n) + " at " + n->origin.describe());
  return n->scalar;
}

bool Config::erase(std::string_view path) {
  auto parts = split_path(path);
  if (parts.empty()) return false;
  const std::string last = parts.back();
  parts.pop_back();
  std::string parent;
  for (const auto& p : parts) parent = parent.empty() ? p : parent + "." + p;
  Node* n = const_cast<Node*>(find(*root_, parent));
  if (!n || n->type != Node::Type::kMap) return false;
  for (std::size_t i = 0; i < n->keys.size(); ++i)
    if (n->keys[i] == last) {
      n->keys.erase(n->keys.begin() + static_cast<std::ptrdiff_t>(i));
      n->values.erase(n->values.begin() + static_cast<std::ptrdiff_t>(i));
      return true;
    }
  return false;
}

bool Config::rename_deprecated(std::string_view old_path, std::string_view new_key) {
  const Node* old_node = find(*root_, old_path);
  if (!old_node) return false;
  auto parts = split_path(old_path);
  const std::string last = parts.back();
  parts.pop_back();
  std::string parent;
  for (const auto& p : parts) parent = parent.empty() ? p : parent + "." + p;
  const std::string new_path = parent.empty() ? std::string(new_key) : parent + "." + std::string(new_key);
  const std::string where = old_node->origin.describe();
  if (const Node* n = find(*root_, new_path))
    throw ConfigError("'" + std::string(old_path) + "' (at " + where + ") and '" + new_path + "' (at " +
                      n->origin.describe() + ") are both given; they are one setting: keep '" + new_path +
                      "' ('" + std::string(old_path) + "' is its deprecated name)");
  Node* map = const_cast<Node*>(find(*root_, parent));
  for (auto& k : map->keys)
    if (k == last) k = std::string(new_key);
  log_warn(where + ": '" + std::string(old_path) + "' is deprecated, read as '" + new_path + "' (rename it)");
  return true;
}

void Config::check_keys(std::string_view path, const std::vector<std::string>& allowed) const {
  const Node* n = find(*root_, path);
  if (!n || n->type != Node::Type::kMap) return;
  for (std::size_t i = 0; i < n->keys.size(); ++i)
    if (std::find(allowed.begin(), allowed.end(), n->keys[i]) == allowed.end())
      throw ConfigError(
          unknown_key_message(std::string(path), n->keys[i], n->values[i].origin, allowed));
}

std::vector<Config::Entry> Config::entries() const {
  std::vector<Entry> out;
  collect_entries(*root_, "", out);
  return out;
}

std::string Config::dump() const {
  std::string out;
  dump_node(*root_, 0, out);
  return out;
}

const std::string& Config::source() const { return source_; }

}  // namespace selfmodel
