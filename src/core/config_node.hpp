// Private to src/core/config*.cpp: the config tree (Config::Node) and the text helpers that
// the tree (config.cpp), the scalar rules (config_text.cpp) and the option visitors
// (config_options.cpp) share. Not installed.
#pragma once

#include <cmath>
#include <charconv>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "selfmodel/core/config.hpp"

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

namespace config_detail {

using Node = Config::Node;

// --- text -----------------------------------------------------------------------------------
// Shortest round-trip decimal of x (".nan", ".inf", "-.inf"; integral values get ".0").
std::string fmt_double(double x);
std::string fmt_float(float x);
// A double-quoted YAML string with escapes.
std::string quote(std::string_view s);
std::string join(const std::vector<std::string>& v, std::string_view sep);
// "prefix.key", or "key" when prefix is empty.
std::string join_path(std::string_view prefix, std::string_view key);
// "a.b.c" -> {"a", "b", "c"}; throws ConfigError on an empty part.
std::vector<std::string> split_path(std::string_view path);
// What a node is, for "expected X, found Y" messages.
std::string describe_found(const Node& n);
// The node at the dotted path below root, or nullptr.
const Node* find(const Node& root, std::string_view path);
// The candidate nearest to `key` by edit distance if it is a plausible typo, else "".
std::string closest(std::string_view key, const std::vector<std::string>& candidates);
// "unknown key 'a.b' at <where>; did you mean ...; valid keys in 'a': ...".
std::string unknown_key_message(const std::string& section, const std::string& key,
                                const Origin& where, const std::vector<std::string>& valid);

// --- scalar parsing -------------------------------------------------------------------------
std::optional<double> parse_double(std::string_view s);
std::optional<bool> parse_bool(std::string_view s);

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

// --- fields ---------------------------------------------------------------------------------
// "one of: a, b" for an enum, "range: [lo, hi]" for a constrained number, else "".
std::string range_suffix(const FieldRef& ref, const Range& range);
/// Range/enum check of a field's current value. `where` is appended to messages.
void check_field(const std::string& path, const FieldRef& ref, const Range& range,
                 const std::string& where);
/// Writes the value of `ref` as a YAML flow value.
std::string yaml_value(const FieldRef& ref);
// A double as JSON; NaN and infinities as the strings "nan", "inf", "-inf".
nlohmann::json json_double(double x);

}  // namespace config_detail
}  // namespace selfmodel
