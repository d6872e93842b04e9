// SelfModel files: serialize / deserialize (format versions 1 and 2), save and load.
#include "selfmodel/model/self_model.hpp"

#include <string>

#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/nn/serialize.hpp"

namespace selfmodel {

namespace {

constexpr char kMagic[8] = {'S', 'M', 'S', 'E', 'L', 'F', '\r', '\n'};
/// Version 1: deterministic members only. Version 2 appends the member type and the gaussian
/// members' log-variance bounds; it is written only for gaussian models, so deterministic
/// models keep their version-1 bytes.
constexpr std::uint32_t kVersionDeterministic = 1;
constexpr std::uint32_t kVersion = 2;
constexpr std::uint8_t kMemberDeterministic = 0, kMemberGaussian = 1;

}  // namespace

std::string SelfModel::serialize() const {
  if (members_.empty()) throw ConfigError("SelfModel::serialize: the model is empty");
  const nlohmann::json meta = {{"state_dim", state_dim_},
                               {"action_dim", action_dim_},
                               {"layout_signature", layout_signature_},
                               {"robot", robot_},
                               {"state_names", state_names_},
                               {"action_names", action_names_},
                               {"control_dt", control_dt_},
                               {"info", info_}};
  BinaryWriter p;
  p.str(meta.dump());
  input_norm_.write(p);
  target_norm_.write(p);
  p.u32(static_cast<std::uint32_t>(members_.size()));
  for (const Mlp<float>& m : members_) p.str(serialize_mlp(m));
  if (!probabilistic())
    return seal_envelope(std::string_view(kMagic, sizeof kMagic), kVersionDeterministic,
                         p.data());
  p.u8(kMemberGaussian);
  for (std::size_t k = 0; k < members_.size(); ++k) {
    p.f32_array(max_logvar_[k].data(), static_cast<std::size_t>(state_dim_));
    p.f32_array(min_logvar_[k].data(), static_cast<std::size_t>(state_dim_));
  }
  return seal_envelope(std::string_view(kMagic, sizeof kMagic), kVersion, p.data());
}

SelfModel SelfModel::deserialize(std::string_view bytes, const std::string& source) {
  // Both versions are read: pass the file's own version to open_envelope when it is one of
  // them (anything else is refused there, naming the current version).
  std::uint32_t version = kVersion;
  if (bytes.size() >= 12) {
    std::uint32_t found = 0;
    for (int i = 3; i >= 0; --i)
      found = (found << 8) | static_cast<unsigned char>(bytes[8 + static_cast<std::size_t>(i)]);
    if (found == kVersionDeterministic) version = found;
  }
  const std::string_view payload =
      open_envelope(bytes, source, std::string_view(kMagic, sizeof kMagic), version, "self-model");

  BinaryReader r(payload, source);
  SelfModel m;
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(r.str("meta", 64u << 20));
    m.state_dim_ = meta.at("state_dim").get<int>();
    m.action_dim_ = meta.at("action_dim").get<int>();
    m.layout_signature_ = meta.at("layout_signature").get<std::string>();
    m.robot_ = meta.at("robot").get<std::string>();
    m.state_names_ = meta.at("state_names").get<std::vector<std::string>>();
    m.action_names_ = meta.at("action_names").get<std::vector<std::string>>();
    m.control_dt_ = meta.at("control_dt").get<double>();
    m.info_ = meta.at("info");
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(source + ": bad self-model meta: " + e.what());
  }
  if (m.state_dim_ < 1 || m.action_dim_ < 1 ||
      static_cast<int>(m.state_names_.size()) != m.state_dim_ ||
      static_cast<int>(m.action_names_.size()) != m.action_dim_)
    throw FormatError(source + ": inconsistent self-model dimensions");
  m.input_norm_ = RunningMeanStd::read(r);
  m.target_norm_ = RunningMeanStd::read(r);
  if (m.input_norm_.dim() != m.state_dim_ + m.action_dim_ || m.target_norm_.dim() != m.state_dim_)
    throw FormatError(source + ": normaliser dimensions do not match the state/action sizes");
  const std::uint32_t k = r.u32("ensemble size");
  if (k < 1 || k > 1024) r.fail("implausible ensemble size " + std::to_string(k));
  std::vector<std::string> blobs;
  for (std::uint32_t i = 0; i < k; ++i)
    blobs.push_back(r.str("ensemble member", std::size_t{1} << 31));
  if (version >= 2) {
    const std::uint8_t type = r.u8("member type");
    if (type != kMemberDeterministic && type != kMemberGaussian)
      r.fail("unknown member type " + std::to_string(type) + " (expected 0 deterministic or "
             "1 gaussian)");
    m.member_type_ = type == kMemberGaussian ? MemberType::kGaussian : MemberType::kDeterministic;
    if (m.probabilistic())
      for (std::uint32_t i = 0; i < k; ++i) {
        Eigen::VectorXf hi(m.state_dim_), lo(m.state_dim_);
        r.f32_array(hi.data(), static_cast<std::size_t>(m.state_dim_), "max_logvar");
        r.f32_array(lo.data(), static_cast<std::size_t>(m.state_dim_), "min_logvar");
        if (!hi.allFinite() || !lo.allFinite() || (lo.array() >= hi.array()).any())
          throw FormatError(source + ": member " + std::to_string(i) +
                            " has non-finite or crossed log-variance bounds");
        m.max_logvar_.push_back(hi);
        m.min_logvar_.push_back(lo);
      }
  }
  const int outputs = m.probabilistic() ? 2 * m.state_dim_ : m.state_dim_;
  for (std::uint32_t i = 0; i < k; ++i) {
    Mlp<float> net = deserialize_mlp<float>(blobs[i], source + " (member " + std::to_string(i) + ")");
    if (net.spec().input_dim() != m.state_dim_ + m.action_dim_ ||
        net.spec().output_dim() != outputs || (i > 0 && net.spec() != m.members_[0].spec()))
      throw FormatError(source + ": member " + std::to_string(i) + " has architecture " +
                        net.spec().to_string() + ", which does not fit the model");
    if (!net.params().allFinite())
      throw FormatError(source + ": member " + std::to_string(i) + " has non-finite parameters");
    m.members_.push_back(std::move(net));
  }
  r.expect_end();
  if (!m.input_norm_.mean().allFinite() || !m.input_norm_.var().allFinite() ||
      !m.target_norm_.mean().allFinite() || !m.target_norm_.var().allFinite())
    throw FormatError(source + ": non-finite normaliser statistics");
  m.refresh_cache();
  return m;
}

void save_self_model(const std::filesystem::path& path, const SelfModel& model) {
  write_atomic(path, model.serialize());
}

SelfModel load_self_model(const std::filesystem::path& path, const StateLayout* expected_layout) {
  SelfModel m = SelfModel::deserialize(read_file(path), path.string());
  if (expected_layout) {
    try {
      m.check_layout(*expected_layout);
    } catch (const ConfigError& e) {
      throw ConfigError(path.string() + ": " + e.what());
    }
  }
  return m;
}

}  // namespace selfmodel
