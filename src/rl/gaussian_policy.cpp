#include "selfmodel/rl/gaussian_policy.hpp"

#include <cmath>

#include "selfmodel/core/binary_io.hpp"
#include "selfmodel/core/error.hpp"
#include "selfmodel/core/io.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/serialize.hpp"

namespace selfmodel {
namespace {

constexpr char kMagic[8] = {'S', 'M', 'P', 'O', 'L', '\r', '\n', '\x1a'};
constexpr double kHalfLog2Pi = 0.91893853320467274178;  // ½ log 2π

}  // namespace

void PolicyNetOptions::validate() const {
  selfmodel::validate(*this);
  if (hidden.empty()) throw ConfigError("policy.hidden: expected at least one hidden layer, found none");
}

GaussianPolicy::GaussianPolicy(int obs_dim, int action_dim, const PolicyNetOptions& options,
                               Rng& rng) {
  options.validate();
  if (obs_dim < 1 || action_dim < 1)
    throw ConfigError("GaussianPolicy: expected obs_dim and action_dim >= 1, found " +
                      std::to_string(obs_dim) + " and " + std::to_string(action_dim));
  const Activation act = options.activation;
  std::vector<int> a_sizes{obs_dim}, c_sizes{obs_dim};
  for (int h : options.hidden) {
    a_sizes.push_back(h);
    c_sizes.push_back(h);
  }
  a_sizes.push_back(action_dim);
  c_sizes.push_back(1);
  actor_ = Mlp<double>(MlpSpec(a_sizes, act, Activation::kIdentity));
  critic_ = Mlp<double>(MlpSpec(c_sizes, act, Activation::kIdentity));
  std::vector<double> a_gains(options.hidden.size(), options.hidden_gain), c_gains = a_gains;
  a_gains.push_back(options.actor_output_gain);
  c_gains.push_back(options.critic_output_gain);
  const MlpInit scheme = options.orthogonal_init ? MlpInit::kOrthogonal : MlpInit::kDefault;
  actor_.init(scheme, rng, a_gains);
  critic_.init(scheme, rng, c_gains);
  log_std_ = Eigen::VectorXd::Constant(action_dim, options.init_log_std);
  normalizer_ = RunningMeanStd(obs_dim, options.obs_eps, options.obs_clip);
}

void GaussianPolicy::ensure_scratch(Eigen::Index n) {
  if (actor_ws_.max_batch() < n || !actor_ws_.fits(actor_.spec())) actor_ws_.resize(actor_.spec(), n);
  if (critic_ws_.max_batch() < n || !critic_ws_.fits(critic_.spec()))
    critic_ws_.resize(critic_.spec(), n);
  if (obs_scratch_.rows() != obs_dim() || obs_scratch_.cols() < n) obs_scratch_.resize(obs_dim(), n);
}

void GaussianPolicy::act(const Eigen::Ref<const Eigen::MatrixXd>& obs, bool deterministic, Rng& rng,
                         Eigen::Ref<Eigen::MatrixXd> actions) {
  if (obs.rows() != obs_dim() || actions.rows() != action_dim() || actions.cols() != obs.cols())
    throw ConfigError("GaussianPolicy::act: expected obs " + std::to_string(obs_dim()) +
                      "×N and actions " + std::to_string(action_dim()) + "×N, found " +
                      std::to_string(obs.rows()) + "×" + std::to_string(obs.cols()) + " and " +
                      std::to_string(actions.rows()) + "×" + std::to_string(actions.cols()));
  const Eigen::Index n = obs.cols();
  if (n == 0) return;
  ensure_scratch(n);
  auto x = obs_scratch_.leftCols(n);
  normalizer_.normalize(obs, x);
  actions = actor_.forward(x, actor_ws_);
  if (deterministic) return;
  for (Eigen::Index j = 0; j < n; ++j)
    for (int k = 0; k < action_dim(); ++k) actions(k, j) += std::exp(log_std_[k]) * rng.normal();
}

void GaussianPolicy::sample_normalized(const Eigen::Ref<const Eigen::MatrixXd>& obs_norm, Rng& rng,
                                       Eigen::Ref<Eigen::MatrixXd> actions,
                                       Eigen::Ref<Eigen::VectorXd> log_prob) {
  const Eigen::Index n = obs_norm.cols();
  ensure_scratch(n);
  const auto mean = actor_.forward(obs_norm, actor_ws_);
  const double const_term = log_std_.sum() + action_dim() * kHalfLog2Pi;
  for (Eigen::Index j = 0; j < n; ++j) {
    double sq = 0.0;
    for (int k = 0; k < action_dim(); ++k) {
      const double eps = rng.normal();
      actions(k, j) = mean(k, j) + std::exp(log_std_[k]) * eps;
      sq += eps * eps;
    }
    log_prob[j] = -0.5 * sq - const_term;
  }
}

void GaussianPolicy::value_normalized(const Eigen::Ref<const Eigen::MatrixXd>& obs_norm,
                                      Eigen::Ref<Eigen::VectorXd> values) {
  ensure_scratch(obs_norm.cols());
  values = critic_.forward(obs_norm, critic_ws_).row(0).transpose();
}

void GaussianPolicy::value(const Eigen::Ref<const Eigen::MatrixXd>& obs,
                           Eigen::Ref<Eigen::VectorXd> values) {
  const Eigen::Index n = obs.cols();
  ensure_scratch(n);
  auto x = obs_scratch_.leftCols(n);
  normalizer_.normalize(obs, x);
  values = critic_.forward(x, critic_ws_).row(0).transpose();
}

void GaussianPolicy::log_prob(const Eigen::Ref<const Eigen::MatrixXd>& actions,
                              const Eigen::Ref<const Eigen::MatrixXd>& mean,
                              const Eigen::Ref<const Eigen::VectorXd>& log_std,
                              Eigen::Ref<Eigen::VectorXd> out) {
  const double const_term = log_std.sum() + static_cast<double>(log_std.size()) * kHalfLog2Pi;
  // Scalar std::exp: GCC 12 warns falsely inside Eigen's AVX-512 exp (as for GCC bug 105593).
  Eigen::ArrayXd inv_std(log_std.size());
  for (Eigen::Index k = 0; k < log_std.size(); ++k) inv_std[k] = std::exp(-log_std[k]);
  for (Eigen::Index j = 0; j < actions.cols(); ++j) {
    const double sq = ((actions.col(j) - mean.col(j)).array() * inv_std).square().sum();
    out[j] = -0.5 * sq - const_term;
  }
}

double GaussianPolicy::entropy() const {
  return log_std_.sum() + static_cast<double>(action_dim()) * (0.5 + kHalfLog2Pi);
}

std::string GaussianPolicy::serialize() const {
  BinaryWriter p;
  p.u32(static_cast<std::uint32_t>(obs_dim()));
  p.u32(static_cast<std::uint32_t>(action_dim()));
  p.str(serialize_mlp(actor_));
  p.str(serialize_mlp(critic_));
  p.f64_array(log_std_.data(), static_cast<std::size_t>(log_std_.size()));
  normalizer_.write(p);
  p.str(metadata_.dump());
  return seal_envelope(std::string_view(kMagic, sizeof kMagic), kPolicyFormatVersion, p.data());
}

GaussianPolicy GaussianPolicy::deserialize(std::string_view bytes, const std::string& source) {
  const std::string_view payload = open_envelope(
      bytes, source, std::string_view(kMagic, sizeof kMagic), kPolicyFormatVersion, "policy");

  BinaryReader pr(payload, source);
  GaussianPolicy pol;
  const int obs_dim = static_cast<int>(pr.u32("obs_dim"));
  const int action_dim = static_cast<int>(pr.u32("action_dim"));
  if (obs_dim < 1 || action_dim < 1 || obs_dim > (1 << 20) || action_dim > (1 << 20))
    pr.fail("implausible dimensions " + std::to_string(obs_dim) + ", " + std::to_string(action_dim));
  const std::string actor_bytes = pr.str("actor", std::size_t{1} << 30);
  const std::string critic_bytes = pr.str("critic", std::size_t{1} << 30);
  pol.actor_ = deserialize_mlp<double>(actor_bytes, source + " (actor)");
  pol.critic_ = deserialize_mlp<double>(critic_bytes, source + " (critic)");
  if (pol.actor_.spec().input_dim() != obs_dim || pol.actor_.spec().output_dim() != action_dim ||
      pol.critic_.spec().input_dim() != obs_dim || pol.critic_.spec().output_dim() != 1)
    pr.fail("actor/critic shapes do not match obs_dim " + std::to_string(obs_dim) +
            " and action_dim " + std::to_string(action_dim));
  pol.log_std_.resize(action_dim);
  pr.f64_array(pol.log_std_.data(), static_cast<std::size_t>(action_dim), "log_std");
  pol.normalizer_ = RunningMeanStd::read(pr);
  if (pol.normalizer_.dim() != obs_dim) pr.fail("normaliser dimension does not match obs_dim");
  const std::string meta = pr.str("metadata", std::size_t{1} << 24);
  pr.expect_end();
  try {
    pol.metadata_ = nlohmann::json::parse(meta);
  } catch (const nlohmann::json::exception& e) {
    throw FormatError(source + ": policy metadata is not valid JSON: " + e.what());
  }
  pol.normalizer_.set_frozen(true);
  return pol;
}

void save_policy(const std::filesystem::path& path, const GaussianPolicy& policy) {
  write_atomic(path, policy.serialize());
}

GaussianPolicy load_policy(const std::filesystem::path& path) {
  const std::string bytes = read_file(path);
  return GaussianPolicy::deserialize(bytes, path.string());
}

}  // namespace selfmodel
