// The option visitors of the config: loading a section into an options struct (OptionLoader),
// checking ranges (OptionValidator), and writing YAML and JSON (YamlOptionWriter,
// JsonOptionWriter). The tree and the scalar rules come from config_node.hpp.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "config_node.hpp"

namespace selfmodel {

using namespace config_detail;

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

  // The node of `key` in the frame's mapping (nullptr if absent or the section is absent),
  // marked as used; the last one wins if the key repeats.
  static const Node* take(Frame& f, std::string_view key) {
    const Node* found = nullptr;
    if (f.node) {
      for (std::size_t i = 0; i < f.node->keys.size(); ++i)
        if (f.node->keys[i] == key) {
          f.used[i] = true;
          found = &f.node->values[i];
        }
    }
    return found;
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
  const Node* child = Impl::take(f, key);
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

// The position of the name in `n` in the slot's table; ConfigError naming `path`, the valid
// names, what was found and where (with the closest name when it looks like a typo).
std::size_t read_enum(const std::string& path, const Node& n, const FieldRef::EnumSlot& slot) {
  const std::string expect = "one of {" + join(slot.names, ", ") + "}";
  if (n.type != Node::Type::kScalar) type_error(path, expect, n);
  const auto it = std::find(slot.names.begin(), slot.names.end(), n.scalar);
  if (it == slot.names.end()) {
    std::string msg = path + ": expected " + expect + ", found " + quote(n.scalar) + " at " +
                      n.origin.describe();
    const std::string guess = closest(n.scalar, slot.names);
    if (!guess.empty()) msg += "; did you mean '" + guess + "'?";
    throw ConfigError(msg);
  }
  return static_cast<std::size_t>(it - slot.names.begin());
}

}  // namespace

void OptionLoader::field(std::string_view key, FieldRef ref, std::string_view /*doc*/,
                         const Range& range) {
  auto& f = impl_->stack.back();
  impl_->declare(f, key);
  const std::string path = join_path(f.path, key);
  const Node* n = Impl::take(f, key);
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
      slot->index = read_enum(path, *n, *slot);
      break;
    }
    case K::kEnumList: {
      auto* slot = static_cast<FieldRef::EnumSlot*>(ref.ptr);
      const std::string expect = "a list of names, each one of {" + join(slot->names, ", ") + "}";
      slot->indices = read_list<std::size_t>(
          path, *n, expect,
          [&](const std::string& p, const Node& item) { return read_enum(p, item, *slot); });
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
    case K::kEnumList: {
      const auto* slot = static_cast<const FieldRef::EnumSlot*>(ref.ptr);
      v = nlohmann::json::array();
      for (std::size_t i : slot->indices)
        v.push_back(i < slot->names.size() ? nlohmann::json(slot->names[i]) : nlohmann::json(nullptr));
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
