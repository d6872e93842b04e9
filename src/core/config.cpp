#include "selfmodel/core/config.hpp"
#include "selfmodel/core/input_limits.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "selfmodel/core/io.hpp"

namespace selfmodel {

// ---------------------------------------------------------------------------------------------
// The tree. Our own node type (instead of keeping YAML::Node) so that provenance survives
// overrides and yaml-cpp stays a private dependency.
struct Config::Node {
  enum class Type { kNull, kScalar, kSequence, kMap };
  Type type = Type::kNull;
  std::string scalar;                 // kScalar: text as written, without quotes
  bool quoted = false;                // kScalar: was a quoted (hence string) scalar
  std::vector<Node> items;            // kSequence
  std::vector<std::string> keys;      // kMap, file order
  std::vector<Node> values;           // kMap, parallel to keys
  Origin origin;                      // map entry: where its key is; otherwise where it is

  const Node* child(std::string_view key) const {
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] == key) return &values[i];
    return nullptr;
  }
  Node* child(std::string_view key) {
    return const_cast<Node*>(static_cast<const Node*>(this)->child(key));
  }
};

namespace {

using Node = Config::Node;

std::string fmt_double(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::string s = fmt::format("{}", x);  // shortest representation that round-trips
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string fmt_float(float x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  std::string s = fmt::format("{}", x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quote(std::string_view s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7F) out += fmt::format("\\x{:02x}", c);
        else out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string join(const std::vector<std::string>& v, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += sep;
    out += v[i];
  }
  return out;
}

std::string join_path(std::string_view prefix, std::string_view key) {
  if (prefix.empty()) return std::string(key);
  return std::string(prefix) + "." + std::string(key);
}

std::vector<std::string> split_path(std::string_view path) {
  std::vector<std::string> parts;
  if (path.empty()) return parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    parts.emplace_back(path.substr(start, dot == std::string_view::npos ? dot : dot - start));
    if (dot == std::string_view::npos) break;
    start = dot + 1;
  }
  return parts;
}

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

std::string describe_found(const Node& n) {
  switch (n.type) {
    case Node::Type::kNull: return "null (an empty value)";
    case Node::Type::kScalar: return (n.quoted ? "string " : "") + quote(n.scalar);
    case Node::Type::kSequence: return "a sequence";
    case Node::Type::kMap: return "a mapping (section)";
  }
  return "?";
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

const Node* find(const Node& root, std::string_view path) {
  const Node* n = &root;
  for (const auto& part : split_path(path)) {
    if (n->type != Node::Type::kMap) return nullptr;
    n = n->child(part);
    if (!n) return nullptr;
  }
  return n;
}

std::string closest(std::string_view key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  // Suggest only plausible typos, not arbitrary keys.
  const std::size_t limit = std::max<std::size_t>(2, key.size() / 3);
  return best_d <= limit ? best : std::string();
}

std::string unknown_key_message(const std::string& section, const std::string& key,
                                const Origin& where, const std::vector<std::string>& valid) {
  std::string msg = "unknown key '" + join_path(section, key) + "' at " + where.describe();
  const std::string guess = closest(key, valid);
  if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
  msg += (section.empty() ? std::string("; valid top-level keys: ")
                          : "; valid keys in '" + section + "': ");
  msg += valid.empty() ? std::string("(none)") : join(valid, ", ");
  return msg;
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

// --- scalar parsing -----------------------------------------------------------------------

std::optional<double> parse_double(std::string_view s) {
  if (s == ".inf" || s == ".Inf" || s == ".INF" || s == "+.inf" || s == "+.Inf" || s == "+.INF")
    return std::numeric_limits<double>::infinity();
  if (s == "-.inf" || s == "-.Inf" || s == "-.INF") return -std::numeric_limits<double>::infinity();
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  // Only decimal notation: reject from_chars' "inf"/"nan" spellings, which YAML does not use.
  for (char c : s)
    if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' ||
          c == '-' || c == '+'))
      return std::nullopt;
  double x = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return x;
}

template <class Int>
std::optional<Int> parse_integer(std::string_view s) {
  std::string_view t = s;
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  Int v{};
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (!t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size()) return v;
  if (r.ec == std::errc::result_out_of_range) return std::nullopt;
  // Also accept integral values written in float notation (e.g. 1e6 steps) when exact.
  const auto d = parse_double(s);
  if (!d || !std::isfinite(*d) || std::floor(*d) != *d || std::fabs(*d) > 9007199254740992.0)
    return std::nullopt;
  if (*d < static_cast<double>(std::numeric_limits<Int>::min()) ||
      *d > static_cast<double>(std::numeric_limits<Int>::max()))
    return std::nullopt;
  return static_cast<Int>(*d);
}

std::optional<bool> parse_bool(std::string_view s) {
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

std::string range_suffix(const FieldRef& ref, const Range& range) {
  if (ref.kind == FieldRef::Kind::kEnum) {
    const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
    return "one of: " + join(slot->names, ", ");
  }
  if (range.unconstrained()) return "";
  return "range: " + range.describe();
}

void check_range(const std::string& path, double x, const std::string& text, const Range& range,
                 const std::string& where) {
  if (!range.contains(x))
    throw ConfigError(path + " = " + text + " is out of range (must be " + range.describe() +
                      ")" + where);
}

/// Range/enum check of a field's current value. `where` is appended to messages.
void check_field(const std::string& path, const FieldRef& ref, const Range& range,
                 const std::string& where) {
  using K = FieldRef::Kind;
  switch (ref.kind) {
    case K::kDouble: {
      const double x = *static_cast<double*>(ref.ptr);
      check_range(path, x, fmt_double(x), range, where);
      break;
    }
    case K::kFloat: {
      const float x = *static_cast<float*>(ref.ptr);
      check_range(path, x, fmt_float(x), range, where);
      break;
    }
    case K::kInt: {
      const int x = *static_cast<int*>(ref.ptr);
      check_range(path, x, std::to_string(x), range, where);
      break;
    }
    case K::kInt64: {
      const auto x = *static_cast<std::int64_t*>(ref.ptr);
      check_range(path, static_cast<double>(x), std::to_string(x), range, where);
      break;
    }
    case K::kUint64: {
      const auto x = *static_cast<std::uint64_t*>(ref.ptr);
      check_range(path, static_cast<double>(x), std::to_string(x), range, where);
      break;
    }
    case K::kIntList: {
      const auto& v = *static_cast<std::vector<int>*>(ref.ptr);
      for (std::size_t i = 0; i < v.size(); ++i)
        check_range(path + "[" + std::to_string(i) + "]", v[i], std::to_string(v[i]), range,
                    where);
      break;
    }
    case K::kDoubleList: {
      const auto& v = *static_cast<std::vector<double>*>(ref.ptr);
      for (std::size_t i = 0; i < v.size(); ++i)
        check_range(path + "[" + std::to_string(i) + "]", v[i], fmt_double(v[i]), range, where);
      break;
    }
    case K::kOptionalDouble: {
      const auto& v = *static_cast<std::optional<double>*>(ref.ptr);
      if (v) check_range(path, *v, fmt_double(*v), range, where);
      break;
    }
    case K::kEnum: {
      const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
      if (slot->index >= slot->names.size())
        throw ConfigError(path + " holds an enum value missing from its name table (valid: " +
                          join(slot->names, ", ") + ")" + where);
      break;
    }
    case K::kBool:
    case K::kString:
    case K::kStringList:
      break;
  }
}

/// Writes the value of `ref` as a YAML flow value.
std::string yaml_value(const FieldRef& ref) {
  using K = FieldRef::Kind;
  switch (ref.kind) {
    case K::kDouble: return fmt_double(*static_cast<double*>(ref.ptr));
    case K::kFloat: return fmt_float(*static_cast<float*>(ref.ptr));
    case K::kInt: return std::to_string(*static_cast<int*>(ref.ptr));
    case K::kInt64: return std::to_string(*static_cast<std::int64_t*>(ref.ptr));
    case K::kUint64: return std::to_string(*static_cast<std::uint64_t*>(ref.ptr));
    case K::kBool: return *static_cast<bool*>(ref.ptr) ? "true" : "false";
    case K::kString: return quote(*static_cast<std::string*>(ref.ptr));
    case K::kIntList: {
      std::vector<std::string> p;
      for (int x : *static_cast<std::vector<int>*>(ref.ptr)) p.push_back(std::to_string(x));
      return "[" + join(p, ", ") + "]";
    }
    case K::kDoubleList: {
      std::vector<std::string> p;
      for (double x : *static_cast<std::vector<double>*>(ref.ptr)) p.push_back(fmt_double(x));
      return "[" + join(p, ", ") + "]";
    }
    case K::kStringList: {
      std::vector<std::string> p;
      for (const auto& x : *static_cast<std::vector<std::string>*>(ref.ptr)) p.push_back(quote(x));
      return "[" + join(p, ", ") + "]";
    }
    case K::kOptionalDouble: {
      const auto& v = *static_cast<std::optional<double>*>(ref.ptr);
      return v ? fmt_double(*v) : "null";
    }
    case K::kEnum: {
      const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
      return slot->index < slot->names.size() ? slot->names[slot->index]
                                              : std::string("null  # invalid enum value");
    }
  }
  return "";
}

nlohmann::json json_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

}  // namespace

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

// ---------------------------------------------------------------------------------------------
// Loader

namespace detail {

struct OptionLoader::Impl {
  struct Frame {
    const Node* node = nullptr;  // the mapping, or nullptr if the section is absent
    std::string path;
    std::vector<std::string> declared;
    std::vector<bool> used;
  };
  std::vector<Frame> stack;

  void push(const Node* n, std::string path) {
    Frame f;
    if (n && n->type == Node::Type::kMap) {
      f.node = n;
      f.used.assign(n->keys.size(), false);
    } else if (n && n->type != Node::Type::kNull) {
      throw ConfigError("expected a section (a mapping of keys) at '" + path + "', found " +
                        describe_found(*n) + " at " + n->origin.describe());
    }
    f.path = std::move(path);
    stack.push_back(std::move(f));
  }

  // A key declared twice by one visit() is a bug in the option struct; say so early.
  static void declare(Frame& f, std::string_view key) {
    if (std::find(f.declared.begin(), f.declared.end(), key) != f.declared.end())
      throw ConfigError("option struct declares key '" + join_path(f.path, key) + "' twice");
    f.declared.emplace_back(key);
  }

  void check_unknown(const Frame& f) const {
    if (!f.node) return;
    for (std::size_t i = 0; i < f.used.size(); ++i)
      if (!f.used[i])
        throw ConfigError(
            unknown_key_message(f.path, f.node->keys[i], f.node->values[i].origin, f.declared));
  }
};

OptionLoader::OptionLoader(const Config& config, std::string_view section_path)
    : impl_(std::make_unique<Impl>()) {
  impl_->push(find(config.root(), section_path), std::string(section_path));
}

OptionLoader::~OptionLoader() = default;

void OptionLoader::finish() {
  if (impl_->stack.size() != 1) throw ConfigError("internal: unbalanced option sections");
  impl_->check_unknown(impl_->stack.back());
}

void OptionLoader::enter_section(std::string_view key, std::string_view /*doc*/) {
  auto& f = impl_->stack.back();
  impl_->declare(f, key);
  const Node* child = nullptr;
  if (f.node) {
    for (std::size_t i = 0; i < f.node->keys.size(); ++i)
      if (f.node->keys[i] == key) {
        f.used[i] = true;
        child = &f.node->values[i];
      }
  }
  impl_->push(child, join_path(f.path, key));
}

void OptionLoader::leave_section() {
  impl_->check_unknown(impl_->stack.back());
  impl_->stack.pop_back();
}

namespace {

[[noreturn]] void type_error(const std::string& path, const std::string& expected,
                             const Node& found) {
  throw ConfigError(path + ": expected " + expected + ", found " + describe_found(found) +
                    " at " + found.origin.describe());
}

const std::string& plain_scalar(const std::string& path, const std::string& expected,
                                const Node& n) {
  if (n.type != Node::Type::kScalar || n.quoted) type_error(path, expected, n);
  return n.scalar;
}

double read_double(const std::string& path, const Node& n, const std::string& expected) {
  const auto d = parse_double(plain_scalar(path, expected, n));
  if (!d) type_error(path, expected, n);
  return *d;
}

template <class Int>
Int read_int(const std::string& path, const Node& n, const std::string& expected) {
  const auto v = parse_integer<Int>(plain_scalar(path, expected, n));
  if (!v) type_error(path, expected, n);
  return *v;
}

template <class T, class F>
std::vector<T> read_list(const std::string& path, const Node& n, const std::string& expected,
                         F&& read_item) {
  if (n.type != Node::Type::kSequence) type_error(path, expected, n);
  std::vector<T> out;
  for (std::size_t i = 0; i < n.items.size(); ++i)
    out.push_back(read_item(path + "[" + std::to_string(i) + "]", n.items[i]));
  return out;
}

}  // namespace

void OptionLoader::field(std::string_view key, FieldRef ref, std::string_view /*doc*/,
                         const Range& range) {
  auto& f = impl_->stack.back();
  impl_->declare(f, key);
  const std::string path = join_path(f.path, key);
  const Node* n = nullptr;
  if (f.node) {
    for (std::size_t i = 0; i < f.node->keys.size(); ++i)
      if (f.node->keys[i] == key) {
        f.used[i] = true;
        n = &f.node->values[i];
      }
  }
  if (!n) {
    // A default out of range is a bug in the option struct, but report it the same way.
    check_field(path, ref, range, " (the built-in default)");
    return;
  }
  using K = FieldRef::Kind;
  const std::string expected = field_kind_name(ref.kind);
  switch (ref.kind) {
    case K::kDouble:
      *static_cast<double*>(ref.ptr) = read_double(path, *n, expected);
      break;
    case K::kFloat: {
      const double d = read_double(path, *n, expected);
      if (std::isfinite(d) && std::fabs(d) > std::numeric_limits<float>::max())
        throw ConfigError(path + ": " + n->scalar + " does not fit in a float, at " +
                          n->origin.describe());
      *static_cast<float*>(ref.ptr) = static_cast<float>(d);
      break;
    }
    case K::kInt:
      *static_cast<int*>(ref.ptr) = read_int<int>(path, *n, expected);
      break;
    case K::kInt64:
      *static_cast<std::int64_t*>(ref.ptr) = read_int<std::int64_t>(path, *n, expected);
      break;
    case K::kUint64:
      *static_cast<std::uint64_t*>(ref.ptr) = read_int<std::uint64_t>(path, *n, expected);
      break;
    case K::kBool: {
      const auto b = parse_bool(plain_scalar(path, expected, *n));
      if (!b) type_error(path, expected, *n);
      *static_cast<bool*>(ref.ptr) = *b;
      break;
    }
    case K::kString:
      if (n->type != Node::Type::kScalar) type_error(path, expected, *n);
      *static_cast<std::string*>(ref.ptr) = n->scalar;
      break;
    case K::kIntList:
      *static_cast<std::vector<int>*>(ref.ptr) =
          read_list<int>(path, *n, expected, [](const std::string& p, const Node& item) {
            return read_int<int>(p, item, "an integer (32-bit)");
          });
      break;
    case K::kDoubleList:
      *static_cast<std::vector<double>*>(ref.ptr) =
          read_list<double>(path, *n, expected, [](const std::string& p, const Node& item) {
            return read_double(p, item, "a number");
          });
      break;
    case K::kStringList:
      *static_cast<std::vector<std::string>*>(ref.ptr) = read_list<std::string>(
          path, *n, expected, [](const std::string& p, const Node& item) {
            if (item.type != Node::Type::kScalar) type_error(p, "a string", item);
            return item.scalar;
          });
      break;
    case K::kOptionalDouble:
      if (n->type == Node::Type::kNull)
        static_cast<std::optional<double>*>(ref.ptr)->reset();
      else
        *static_cast<std::optional<double>*>(ref.ptr) = read_double(path, *n, expected);
      break;
    case K::kEnum: {
      auto* slot = static_cast<FieldRef::EnumSlot*>(ref.ptr);
      const std::string expect = "one of {" + join(slot->names, ", ") + "}";
      if (n->type != Node::Type::kScalar) type_error(path, expect, *n);
      const auto it = std::find(slot->names.begin(), slot->names.end(), n->scalar);
      if (it == slot->names.end()) {
        std::string msg = path + ": expected " + expect + ", found " + quote(n->scalar) +
                          " at " + n->origin.describe();
        const std::string guess = closest(n->scalar, slot->names);
        if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
        throw ConfigError(msg);
      }
      slot->index = static_cast<std::size_t>(it - slot->names.begin());
      break;
    }
  }
  check_field(path, ref, range, " at " + n->origin.describe());
}

// ---------------------------------------------------------------------------------------------
// Validator

OptionValidator::OptionValidator(std::string_view section_path) {
  if (!section_path.empty()) path_.emplace_back(section_path);
}

void OptionValidator::field(std::string_view key, FieldRef ref, std::string_view /*doc*/,
                            const Range& range) {
  std::string prefix;
  for (const auto& p : path_) prefix = join_path(prefix, p);
  check_field(join_path(prefix, key), ref, range, "");
}

void OptionValidator::enter_section(std::string_view key, std::string_view /*doc*/) {
  path_.emplace_back(key);
}

void OptionValidator::leave_section() { path_.pop_back(); }

// ---------------------------------------------------------------------------------------------
// YAML writer

namespace {

void comment_lines(std::string& out, const std::string& pad, std::string_view doc,
                   const std::string& suffix) {
  std::string text(doc);
  if (!suffix.empty()) text += text.empty() ? suffix : " (" + suffix + ")";
  if (text.empty()) return;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out += pad + "# " + line + "\n";
}

}  // namespace

YamlOptionWriter::YamlOptionWriter(std::string_view section_path) {
  for (const auto& part : split_path(section_path)) {
    out_ += std::string(static_cast<std::size_t>(2 * depth_), ' ') + part + ":\n";
    ++depth_;
  }
}

std::string YamlOptionWriter::str() const { return out_; }

void YamlOptionWriter::field(std::string_view key, FieldRef ref, std::string_view doc,
                             const Range& range) {
  const std::string pad(static_cast<std::size_t>(2 * depth_), ' ');
  if (after_section_) out_ += "\n";  // separate a field from a section just closed
  after_section_ = false;
  comment_lines(out_, pad, doc, range_suffix(ref, range));
  out_ += pad + std::string(key) + ": " + yaml_value(ref) + "\n";
  first_at_depth_ = false;
}

void YamlOptionWriter::enter_section(std::string_view key, std::string_view doc) {
  const std::string pad(static_cast<std::size_t>(2 * depth_), ' ');
  if (!first_at_depth_) out_ += "\n";  // a blank line before each section reads better
  after_section_ = false;
  comment_lines(out_, pad, doc, "");
  out_ += pad + std::string(key) + ":\n";
  ++depth_;
  first_at_depth_ = true;
}

void YamlOptionWriter::leave_section() {
  --depth_;
  first_at_depth_ = false;
  after_section_ = true;
}

// ---------------------------------------------------------------------------------------------
// JSON writer

void JsonOptionWriter::field(std::string_view key, FieldRef ref, std::string_view /*doc*/,
                             const Range& /*range*/) {
  using K = FieldRef::Kind;
  nlohmann::json v;
  switch (ref.kind) {
    case K::kDouble: v = json_double(*static_cast<double*>(ref.ptr)); break;
    case K::kFloat: {
      // Via the float's shortest decimal form, so 1e-8f appears as 1e-08, not 9.99999993922529e-09.
      const float x = *static_cast<float*>(ref.ptr);
      v = std::isfinite(x) ? nlohmann::json(std::stod(fmt::format("{}", x))) : json_double(x);
      break;
    }
    case K::kInt: v = *static_cast<int*>(ref.ptr); break;
    case K::kInt64: v = *static_cast<std::int64_t*>(ref.ptr); break;
    case K::kUint64: v = *static_cast<std::uint64_t*>(ref.ptr); break;
    case K::kBool: v = *static_cast<bool*>(ref.ptr); break;
    case K::kString: v = *static_cast<std::string*>(ref.ptr); break;
    case K::kIntList: v = *static_cast<std::vector<int>*>(ref.ptr); break;
    case K::kDoubleList:
      v = nlohmann::json::array();
      for (double x : *static_cast<std::vector<double>*>(ref.ptr)) v.push_back(json_double(x));
      break;
    case K::kStringList: v = *static_cast<std::vector<std::string>*>(ref.ptr); break;
    case K::kOptionalDouble: {
      const auto& o = *static_cast<std::optional<double>*>(ref.ptr);
      v = o ? json_double(*o) : nlohmann::json(nullptr);
      break;
    }
    case K::kEnum: {
      const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
      v = slot->index < slot->names.size() ? nlohmann::json(slot->names[slot->index])
                                           : nlohmann::json(nullptr);
      break;
    }
  }
  stack_.back()[std::string(key)] = std::move(v);
}

void JsonOptionWriter::enter_section(std::string_view key, std::string_view /*doc*/) {
  keys_.emplace_back(key);
  stack_.push_back(nlohmann::json::object());
}

void JsonOptionWriter::leave_section() {
  nlohmann::json done = std::move(stack_.back());
  stack_.pop_back();
  stack_.back()[keys_.back()] = std::move(done);
  keys_.pop_back();
}

}  // namespace detail
}  // namespace selfmodel
