// The scalar rules of the config: how values are written (YAML, JSON), parsed and checked
// against their ranges. Shared by the tree (config.cpp) and the option visitors
// (config_options.cpp) through the private config_node.hpp.
#include <fmt/format.h>

#include <algorithm>

#include "config_node.hpp"

namespace selfmodel::config_detail {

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

std::string describe_found(const Node& n) {
  switch (n.type) {
    case Node::Type::kNull: return "null (an empty value)";
    case Node::Type::kScalar: return (n.quoted ? "string " : "") + quote(n.scalar);
    case Node::Type::kSequence: return "a sequence";
    case Node::Type::kMap: return "a mapping (section)";
  }
  return "?";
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

namespace {

void check_range(const std::string& path, double x, const std::string& text, const Range& range,
                 const std::string& where) {
  if (!range.contains(x))
    throw ConfigError(path + " = " + text + " is out of range (must be " + range.describe() +
                      ")" + where);
}

}  // namespace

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

std::optional<bool> parse_bool(std::string_view s) {
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

std::string range_suffix(const FieldRef& ref, const Range& range) {
  if (ref.kind == FieldRef::Kind::kEnum || ref.kind == FieldRef::Kind::kEnumList) {
    // A quoted enum is written as the string field it once was, comment included.
    const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
    if (slot->style == EnumStyle::kQuoted) return "";
    return (ref.kind == FieldRef::Kind::kEnumList ? "each one of: " : "one of: ") +
           join(slot->names, ", ");
  }
  if (range.unconstrained()) return "";
  return "range: " + range.describe();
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
    case K::kEnumList: {
      const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
      for (std::size_t i = 0; i < slot->indices.size(); ++i)
        if (slot->indices[i] >= slot->names.size())
          throw ConfigError(path + "[" + std::to_string(i) +
                            "] holds an enum value missing from its name table (valid: " +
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
      if (slot->index >= slot->names.size()) return "null  # invalid enum value";
      const std::string& name = slot->names[slot->index];
      return slot->style == EnumStyle::kQuoted ? quote(name) : name;
    }
    case K::kEnumList: {
      const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
      std::vector<std::string> p;
      for (std::size_t i : slot->indices) {
        if (i >= slot->names.size()) return "null  # invalid enum value";
        p.push_back(slot->style == EnumStyle::kQuoted ? quote(slot->names[i]) : slot->names[i]);
      }
      return "[" + join(p, ", ") + "]";
    }
  }
  return "";
}

nlohmann::json json_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

}  // namespace selfmodel::config_detail
