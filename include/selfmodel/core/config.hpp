#pragma once
/// @file
/// Configuration: a YAML tree with provenance, `--set` overrides, and reflection of option
/// structs so that one declaration gives loading, validation and a documented resolved YAML.
///
/// An option struct keeps its defaults in code and lists its fields once:
///
/// @code
///   struct AdamOptions {
///     double beta1 = 0.9;
///     template <class V> void visit(V& v) {
///       v("beta1", beta1, "first-moment decay", Range::closed_open(0.0, 1.0));
///     }
///   };
///   enum class Method { kModelFree, kDyna };
///   // Found by argument-dependent lookup: declare it in Method's namespace.
///   inline const EnumNames<Method>& enum_names(Method) {
///     static const EnumNames<Method> names{{Method::kModelFree, "model_free"}, {Method::kDyna, "dyna"}};
///     return names;
///   }
///   struct PpoOptions {
///     double lr = 3e-4;
///     int epochs = 10;
///     Method method = Method::kDyna;
///     std::optional<double> target_kl;       // YAML null = unset
///     AdamOptions adam;
///     template <class V> void visit(V& v) {
///       v("lr", lr, "Adam learning rate", Range::positive());
///       v("epochs", epochs, "passes over each batch", Range::at_least(1));
///       v("method", method, "how the policy is trained");
///       v("target_kl", target_kl, "early-stop KL (null: off)", Range::positive());
///       v.section("adam", adam, "optimiser");
///     }
///   };
///
///   Config cfg = Config::from_file("run.yaml");          // or Config{} for defaults only
///   cfg.set("ppo.adam.beta1=0.95");                       // --set; later calls win
///   PpoOptions ppo;
///   load_options(cfg, "ppo", ppo);                        // throws ConfigError on bad input
///   std::string yaml = to_yaml(ppo, "ppo");               // every field, documented
/// @endcode
///
/// Supported field types: double, float, int, std::int64_t, std::uint64_t, bool, std::string,
/// std::vector<int>, std::vector<double>, std::vector<std::string>, std::optional<double>,
/// enums and std::vector of an enum (through an ADL-found `enum_names(E)`), and nested sections
/// (any struct with visit()).
/// A Range given for a numeric field applies to every element of a vector field and to an
/// optional<double> when it is set.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "selfmodel/core/error.hpp"

namespace selfmodel {

// ---------------------------------------------------------------------------------------------
// Ranges

/// Allowed interval of a numeric option. Bounds may be open or closed; a missing bound is
/// unbounded. Range::any() admits everything, including NaN and infinities; every other range
/// rejects NaN.
class Range {
 public:
  /// No constraint.
  static Range any() { return Range(); }
  /// x > 0.
  static Range positive() { return greater_than(0.0); }
  /// x >= 0.
  static Range non_negative() { return at_least(0.0); }
  /// x >= lo.
  static Range at_least(double lo) { return Range(lo, false, std::nullopt, false); }
  /// x > lo.
  static Range greater_than(double lo) { return Range(lo, true, std::nullopt, false); }
  /// x <= hi.
  static Range at_most(double hi) { return Range(std::nullopt, false, hi, false); }
  /// x < hi.
  static Range less_than(double hi) { return Range(std::nullopt, false, hi, true); }
  /// lo <= x <= hi.
  static Range closed(double lo, double hi) { return Range(lo, false, hi, false); }
  /// lo <= x < hi.
  static Range closed_open(double lo, double hi) { return Range(lo, false, hi, true); }
  /// lo < x <= hi.
  static Range open_closed(double lo, double hi) { return Range(lo, true, hi, false); }
  /// lo < x < hi.
  static Range open(double lo, double hi) { return Range(lo, true, hi, true); }

  /// Whether x satisfies the range.
  bool contains(double x) const;
  /// Human-readable form, e.g. "> 0", "[0, 1)", "any".
  std::string describe() const;
  /// True for Range::any().
  bool unconstrained() const { return !lo_ && !hi_; }

 private:
  Range() = default;
  Range(std::optional<double> lo, bool lo_open, std::optional<double> hi, bool hi_open)
      : lo_(lo), hi_(hi), lo_open_(lo_open), hi_open_(hi_open) {}
  std::optional<double> lo_, hi_;
  bool lo_open_ = false, hi_open_ = false;
};

/// Name table of an enum option: value ↔ the string used in YAML. Provide it through a free
/// function `const EnumNames<E>& enum_names(E)` in E's namespace (found by ADL).
template <class E>
using EnumNames = std::vector<std::pair<E, std::string>>;

/// The YAML name of an enum value (through enum_names). Throws ConfigError if the value is not
/// in the table (a table missing a value).
template <class E>
std::string enum_to_string(E value) {
  for (const auto& [v, name] : enum_names(value))
    if (v == value) return name;
  throw ConfigError("enum value " + std::to_string(static_cast<long long>(value)) +
                    " has no name in its enum_names table");
}

/// The enum value named `name`; throws ConfigError listing the valid names otherwise.
template <class E>
E enum_from_string(std::string_view name) {
  std::string valid;
  for (const auto& [v, n] : enum_names(E{})) {
    if (n == name) return v;
    valid += (valid.empty() ? "" : ", ") + n;
  }
  throw ConfigError("expected one of {" + valid + "}, found '" + std::string(name) + "'");
}

/// How an enum field is written by to_yaml (loading accepts both forms).
enum class EnumStyle {
  kBare,    ///< `key: name`, with a "one of: ..." comment listing the names
  kQuoted,  ///< `key: "name"`, no list in the comment: the form of a string field, for fields
            ///< that were strings once, so that the configs written before and after agree
};

// ---------------------------------------------------------------------------------------------
// Reflection

/// Type-erased reference to one option field, handed to OptionVisitor implementations.
struct FieldRef {
  /// The C++ type of the referenced field.
  enum class Kind {
    kDouble, kFloat, kInt, kInt64, kUint64, kBool, kString,
    kIntList, kDoubleList, kStringList, kOptionalDouble, kEnum, kEnumList
  };
  /// An enum field (kEnum) or a list of enums (kEnumList) seen through its name table; an index
  /// equal to names.size() means "value not in the table". Visitors that load a value set
  /// `index` (kEnum) or `indices` (kEnumList).
  struct EnumSlot {
    std::vector<std::string> names;    ///< the table's names, in table order
    std::size_t index = 0;             ///< kEnum: the value's position in `names`
    std::vector<std::size_t> indices;  ///< kEnumList: each element's position in `names`
    EnumStyle style = EnumStyle::kBare;  ///< how to_yaml writes the names
  };
  Kind kind;
  void* ptr;  ///< points to the field (for kEnum and kEnumList: to an EnumSlot)
};

/// Human-readable name of a field kind ("number", "integer", "list of integers", ...).
std::string field_kind_name(FieldRef::Kind kind);

/// Base of every option visitor. An option struct's `template <class V> void visit(V& v)`
/// calls `v(key, field, doc[, range])` for each field and `v.section(key, sub[, doc])` for
/// each nested struct; it may also be written as `void visit(OptionVisitor& v)`. Keys are
/// snake_case identifiers, unique within their struct. Implementations (loader, validator,
/// YAML/JSON writers) override the protected hooks.
class OptionVisitor {
 public:
  virtual ~OptionVisitor() = default;

  /// A floating-point field (YAML number, .inf, .nan).
  void operator()(std::string_view key, double& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kDouble, &value}, doc, range);
  }
  /// A single-precision field (must fit in a float).
  void operator()(std::string_view key, float& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kFloat, &value}, doc, range);
  }
  /// An integer field (decimal YAML integer).
  void operator()(std::string_view key, int& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kInt, &value}, doc, range);
  }
  /// A 64-bit integer field.
  void operator()(std::string_view key, std::int64_t& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kInt64, &value}, doc, range);
  }
  /// An unsigned 64-bit integer field (seeds).
  void operator()(std::string_view key, std::uint64_t& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kUint64, &value}, doc, range);
  }
  /// A boolean field (true/false).
  void operator()(std::string_view key, bool& value, std::string_view doc) {
    field(key, {FieldRef::Kind::kBool, &value}, doc, Range::any());
  }
  /// A string field (any YAML scalar; quote it in YAML to keep e.g. "007" verbatim).
  void operator()(std::string_view key, std::string& value, std::string_view doc) {
    field(key, {FieldRef::Kind::kString, &value}, doc, Range::any());
  }
  /// A list of integers; `range` applies to each element.
  void operator()(std::string_view key, std::vector<int>& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kIntList, &value}, doc, range);
  }
  /// A list of numbers; `range` applies to each element.
  void operator()(std::string_view key, std::vector<double>& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kDoubleList, &value}, doc, range);
  }
  /// A list of strings.
  void operator()(std::string_view key, std::vector<std::string>& value, std::string_view doc) {
    field(key, {FieldRef::Kind::kStringList, &value}, doc, Range::any());
  }
  /// An optional number: YAML null (or ~) means unset; `range` applies when set.
  void operator()(std::string_view key, std::optional<double>& value, std::string_view doc,
                  const Range& range = Range::any()) {
    field(key, {FieldRef::Kind::kOptionalDouble, &value}, doc, range);
  }
  /// An enum field, named through `enum_names(E)` (found by ADL); `style` says how to_yaml
  /// writes it.
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(std::string_view key, E& value, std::string_view doc,
                  EnumStyle style = EnumStyle::kBare) {
    const EnumNames<E>& table = enum_names(value);
    FieldRef::EnumSlot slot = enum_slot(table, style);
    slot.index = enum_index(table, value);
    field(key, {FieldRef::Kind::kEnum, &slot}, doc, Range::any());
    if (slot.index < table.size()) value = table[slot.index].first;
  }
  /// A list of enum values, each named through `enum_names(E)`; `style` as for one enum.
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(std::string_view key, std::vector<E>& value, std::string_view doc,
                  EnumStyle style = EnumStyle::kBare) {
    const EnumNames<E>& table = enum_names(E{});
    FieldRef::EnumSlot slot = enum_slot(table, style);
    for (const E& e : value) slot.indices.push_back(enum_index(table, e));
    field(key, {FieldRef::Kind::kEnumList, &slot}, doc, Range::any());
    std::vector<E> loaded;
    for (std::size_t i : slot.indices) {
      if (i >= table.size()) return;  // a value missing from the table: the validator reports it
      loaded.push_back(table[i].first);
    }
    value = std::move(loaded);
  }
  /// A nested option struct under `key`.
  template <class T>
  void section(std::string_view key, T& sub, std::string_view doc = {}) {
    enter_section(key, doc);
    sub.visit(*this);
    leave_section();
  }

 protected:
  /// The slot of an enum table (its names, `style`; no value yet).
  template <class E>
  static FieldRef::EnumSlot enum_slot(const EnumNames<E>& table, EnumStyle style) {
    FieldRef::EnumSlot slot;
    for (const auto& entry : table) slot.names.push_back(entry.second);
    slot.style = style;
    return slot;
  }
  /// The first position of `value` in `table`, table.size() if it is missing.
  template <class E>
  static std::size_t enum_index(const EnumNames<E>& table, E value) {
    for (std::size_t i = 0; i < table.size(); ++i)
      if (table[i].first == value) return i;
    return table.size();
  }
  /// Called once per leaf field, in declaration order.
  virtual void field(std::string_view key, FieldRef ref, std::string_view doc,
                     const Range& range) = 0;
  /// Called before the fields of a nested section.
  virtual void enter_section(std::string_view key, std::string_view doc) = 0;
  /// Called after the fields of a nested section.
  virtual void leave_section() = 0;
};

// ---------------------------------------------------------------------------------------------
// The configuration tree

/// Where a configuration value came from.
struct Origin {
  std::string source;  ///< file path, "<string>" name, or "--set" (empty: default / unknown)
  int line = 0;        ///< 1-based line in `source`, 0 if not a file
  int column = 0;      ///< 1-based column, 0 if unknown
  std::string detail;  ///< for --set: the whole assignment text
  /// "file:line:col", "--set a.b=1" or "default".
  std::string describe() const;
};

/// A parsed configuration: a tree of YAML mappings, sequences and scalars with the provenance
/// of every node. Built from an optional YAML file plus `--set` overrides. Copyable (deep copy).
class Config {
 public:
  /// An empty configuration (every option takes its default).
  Config();
  ~Config();
  /// Deep copy.
  Config(const Config& other);
  /// Deep copy assignment.
  Config& operator=(const Config& other);
  /// Move (the source is left empty).
  Config(Config&&) noexcept;
  /// Move assignment (the source is left empty).
  Config& operator=(Config&&) noexcept;

  /// Parses a YAML file whose root is a mapping (or empty). Throws ConfigError with
  /// "file:line:col" on syntax errors, duplicate keys or a non-mapping root; IoError if the
  /// file cannot be read.
  static Config from_file(const std::filesystem::path& path);
  /// Parses YAML text; `source_name` is used in messages in place of a file name. Throws
  /// ConfigError as from_file.
  static Config from_string(std::string_view yaml, std::string_view source_name = "<string>");
  /// A file (empty path: none) then each override in order (later wins). Throws ConfigError
  /// and IoError as from_file and set.
  static Config from_file_and_overrides(const std::filesystem::path& path,
                                        const std::vector<std::string>& overrides);

  /// Applies one override "a.b.c=value": value is parsed as a YAML scalar or flow sequence
  /// (`[1, 2]`); an empty value is null. Creates missing sections; replaces an existing value.
  /// Throws ConfigError if the text has no '=', a key part is empty, the value is not valid
  /// YAML, or a parent key holds a non-mapping value. `origin` names where the value came from
  /// in later messages (e.g. "--steps 0" for a program's own flag); empty: "--set <assignment>".
  void set(std::string_view assignment, std::string_view origin = {});
  /// Applies overrides in order. Throws ConfigError as set.
  void set_all(const std::vector<std::string>& assignments);

  /// Removes the key at the dotted path (and everything under it); false if it was absent. For
  /// a section that a caller reads by hand before load_options (which refuses unknown keys).
  bool erase(std::string_view path);

  /// Reads a key under its deprecated name: if `old_path` exists it becomes `new_key` in the
  /// same mapping (its value and origin kept) and a warning naming where it was given (file:line
  /// or --set) and the new key is logged. Returns whether `old_path` was there. Throws
  /// ConfigError naming both keys and where each was given if the new key exists as well.
  bool rename_deprecated(std::string_view old_path, std::string_view new_key);

  /// Whether the dotted path (e.g. "ppo.adam.beta1"; "" is the root) exists.
  bool has(std::string_view path) const;
  /// Whether the dotted path exists and is a mapping (the root always is).
  bool is_section(std::string_view path) const;
  /// Keys of the mapping at `path` in file order; empty if absent. Throws ConfigError if the
  /// value at `path` is not a mapping.
  std::vector<std::string> keys(std::string_view path = {}) const;
  /// Where the key at `path` was defined. Throws ConfigError if absent.
  Origin origin(std::string_view path) const;
  /// The scalar text at `path` (as written, without quotes). Throws ConfigError if absent or
  /// not a scalar.
  std::string scalar(std::string_view path) const;
  /// Throws ConfigError for the first key of the mapping at `path` not in `allowed`, naming
  /// its origin and the valid keys. Useful when an app loads several sections separately.
  void check_keys(std::string_view path, const std::vector<std::string>& allowed) const;

  /// Every leaf as "dotted.key", value text (flow YAML) and origin, depth first, file order.
  struct Entry {
    std::string path;
    std::string value;
    Origin origin;
  };
  /// Every scalar value of the tree with its dotted path and origin, in document order.
  std::vector<Entry> entries() const;
  /// The tree as YAML (values only, no comments), e.g. for debugging.
  std::string dump() const;
  /// Name of the file this config was read from ("" if none).
  const std::string& source() const;

  /// Opaque tree node (defined in the implementation).
  struct Node;
  /// Internal: the root mapping (opaque outside the library).
  const Node& root() const { return *root_; }

 private:
  std::unique_ptr<Node> root_;
  std::string source_;
};

namespace detail {

/// Loads fields from one section of a Config (implementation of load_options).
class OptionLoader final : public OptionVisitor {
 public:
  /// Loads from the node at `section_path` (dotted; empty: the root) of `config`.
  OptionLoader(const Config& config, std::string_view section_path);
  ~OptionLoader() override;
  /// Checks for unknown keys at the section root; call after visit(). Throws ConfigError
  /// naming the first unknown key.
  void finish();

 protected:
  void field(std::string_view key, FieldRef ref, std::string_view doc,
             const Range& range) override;
  void enter_section(std::string_view key, std::string_view doc) override;
  void leave_section() override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Checks every numeric field against its range and every enum against its table.
class OptionValidator final : public OptionVisitor {
 public:
  /// `section_path` prefixes the field names in error messages.
  explicit OptionValidator(std::string_view section_path);

 protected:
  void field(std::string_view key, FieldRef ref, std::string_view doc,
             const Range& range) override;
  void enter_section(std::string_view key, std::string_view doc) override;
  void leave_section() override;

 private:
  std::vector<std::string> path_;
};

/// Emits documented YAML.
class YamlOptionWriter final : public OptionVisitor {
 public:
  /// `section_path` is the dotted path of the section written.
  explicit YamlOptionWriter(std::string_view section_path);
  /// The YAML text produced so far (closes the prefix sections).
  std::string str() const;

 protected:
  void field(std::string_view key, FieldRef ref, std::string_view doc,
             const Range& range) override;
  void enter_section(std::string_view key, std::string_view doc) override;
  void leave_section() override;

 private:
  std::string out_;
  int depth_ = 0;
  bool first_at_depth_ = true;
  bool after_section_ = false;
};

/// Emits a JSON object.
class JsonOptionWriter final : public OptionVisitor {
 public:
  JsonOptionWriter() = default;
  /// The object built so far.
  nlohmann::json json() const { return stack_.front(); }

 protected:
  void field(std::string_view key, FieldRef ref, std::string_view doc,
             const Range& range) override;
  void enter_section(std::string_view key, std::string_view doc) override;
  void leave_section() override;

 private:
  std::vector<nlohmann::json> stack_{nlohmann::json::object()};
  std::vector<std::string> keys_;
};

}  // namespace detail

/// Fills `opts` from the mapping at dotted `section_path` of `config` ("" = root). Missing keys
/// keep their defaults; a missing section leaves every default. Throws ConfigError for an
/// unknown key (naming key, file:line, the valid keys and the closest one), a wrong type (key,
/// expected type, found text, file:line), or a value out of range (field, value, range) —
/// defaults are range-checked too. Strong guarantee: on an exception `opts` is unchanged.
template <class T>
void load_options(const Config& config, std::string_view section_path, T& opts) {
  T loaded = opts;
  detail::OptionLoader loader(config, section_path);
  loaded.visit(loader);
  loader.finish();
  opts = std::move(loaded);
}

/// Checks every field of `opts` against its declared range / enum table. Throws ConfigError
/// naming the dotted field (prefixed by `section_path`), its value and the allowed range.
/// Inside a member function write `selfmodel::validate(*this)` (the member hides this name).
template <class T>
void validate(const T& opts, std::string_view section_path = {}) {
  T copy = opts;  // visitors take mutable references; validation must not touch the caller's
  detail::OptionValidator v(section_path);
  copy.visit(v);
}

/// Every field of `opts` as YAML with its doc and range as comments, nested under the dotted
/// `section_path` (e.g. "ppo" → "ppo:\n  lr: ..."). Loading the text back with
/// Config::from_string + load_options(…, section_path, …) reproduces `opts` exactly
/// (doubles are written in shortest round-trip form).
template <class T>
std::string to_yaml(const T& opts, std::string_view section_path = {}) {
  T copy = opts;
  detail::YamlOptionWriter w(section_path);
  copy.visit(w);
  return w.str();
}

/// Every field of `opts` as a JSON object (nested sections as objects, enums as names,
/// unset optionals as null, non-finite numbers as strings "inf", "-inf", "nan").
template <class T>
nlohmann::json to_json(const T& opts) {
  T copy = opts;
  detail::JsonOptionWriter w;
  copy.visit(w);
  return w.json();
}

/// Levenshtein distance, used to suggest the closest valid key.
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace selfmodel
