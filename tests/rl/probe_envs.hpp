#pragma once
// Tiny VecEnvs with analytic answers (the probe environments of the PPO test ladder) and a
// point-mass control task. Test-only code.
#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/env/state_layout.hpp"
#include "selfmodel/env/vec_env.hpp"
#include "selfmodel/sim/robot_model.hpp"

namespace selfmodel::test {

// PPO never looks at the layout; VecEnv requires one, so probes borrow the hopper's.
inline const StateLayout& dummy_layout() {
  static const StateLayout layout(*load_robot("hopper"), StateOptions{});
  return layout;
}

// Base of the probes: N envs, per-env episode step counter and return, auto-reset.
class ProbeEnv : public VecEnv {
 public:
  ProbeEnv(int n, int obs_dim, int action_dim) : n_(n), obs_dim_(obs_dim), act_dim_(action_dim),
      t_(n, 0), ret_(n, 0.0), obs_(obs_dim, n) {}
  int num_envs() const override { return n_; }
  int obs_dim() const override { return obs_dim_; }
  int action_dim() const override { return act_dim_; }
  const StateLayout& layout() const override { return dummy_layout(); }
  double control_dt() const override { return 0.1; }
  void reset(std::uint64_t seed, Eigen::Ref<Eigen::MatrixXd> obs) override {
    rngs_.clear();
    for (int i = 0; i < n_; ++i) {
      rngs_.push_back(Rng(seed).derive("env").derive(static_cast<std::uint64_t>(i)));
      start(i);
    }
    obs = obs_;
  }
  void step(const Eigen::Ref<const Eigen::MatrixXd>& actions, VecStep& out) override {
    out.resize(obs_dim_, n_);
    for (int i = 0; i < n_; ++i) {
      const Eigen::VectorXd a = actions.col(i).cwiseMax(-1.0).cwiseMin(1.0);
      bool term = false, trunc = false;
      const double r = transition(i, a, term, trunc);
      ++t_[i];
      ret_[i] += r;
      out.reward[i] = r;
      out.terminated[i] = term;
      out.truncated[i] = trunc && !term;
      out.numerical_failure[i] = 0;
      if (term || trunc) {
        out.final_obs.col(i) = obs_.col(i);
        out.episode_return[i] = ret_[i];
        out.episode_length[i] = t_[i];
        start(i);
      }
      out.obs.col(i) = obs_.col(i);
    }
  }

 protected:
  // Begins an episode of env i: sets obs_.col(i).
  virtual void begin(int i) = 0;
  // Advances env i (updating obs_.col(i) to the next observation), returns the reward.
  virtual double transition(int i, const Eigen::VectorXd& a, bool& term, bool& trunc) = 0;
  void start(int i) {
    t_[i] = 0;
    ret_[i] = 0.0;
    begin(i);
  }
  int n_, obs_dim_, act_dim_;
  std::vector<int> t_;
  std::vector<double> ret_;
  std::vector<Rng> rngs_;
  Eigen::MatrixXd obs_;
};

// Probe 1: obs 0, reward 1, one-step episodes (terminated). V = 1.
class ConstantRewardEnv : public ProbeEnv {
 public:
  explicit ConstantRewardEnv(int n) : ProbeEnv(n, 1, 1) {}
 protected:
  void begin(int i) override { obs_(0, i) = 0.0; }
  double transition(int, const Eigen::VectorXd&, bool& term, bool&) override {
    term = true;
    return 1.0;
  }
};

// Probe 2: obs ±1 at random, reward = obs, one-step episodes. V(±1) = ±1.
class ObsRewardEnv : public ProbeEnv {
 public:
  explicit ObsRewardEnv(int n) : ProbeEnv(n, 1, 1) {}
 protected:
  void begin(int i) override { obs_(0, i) = rngs_[i].uniform() < 0.5 ? -1.0 : 1.0; }
  double transition(int i, const Eigen::VectorXd&, bool& term, bool&) override {
    term = true;
    return obs_(0, i);
  }
};

// Probe 3: obs ±1 at random, reward = 1 − (a − 0.5·obs)², one-step episodes. The optimal action
// mean is 0.5·obs.
class ActionRewardEnv : public ProbeEnv {
 public:
  explicit ActionRewardEnv(int n) : ProbeEnv(n, 1, 1) {}
 protected:
  void begin(int i) override { obs_(0, i) = rngs_[i].uniform() < 0.5 ? -1.0 : 1.0; }
  double transition(int i, const Eigen::VectorXd& a, bool& term, bool&) override {
    term = true;
    const double e = a[0] - 0.5 * obs_(0, i);
    return 1.0 - e * e;
  }
};

// Probe 4: two steps, obs 0 then 1; reward 1 only at the end of step 2 (terminated).
// V(0) = γ, V(1) = 1.
class TwoStepEnv : public ProbeEnv {
 public:
  explicit TwoStepEnv(int n) : ProbeEnv(n, 1, 1) {}
 protected:
  void begin(int i) override { obs_(0, i) = 0.0; }
  double transition(int i, const Eigen::VectorXd&, bool& term, bool&) override {
    if (t_[i] == 0) {
      obs_(0, i) = 1.0;
      return 0.0;
    }
    term = true;
    return 1.0;
  }
};

// Probe 5: obs 0, reward 1 per step, episodes truncated (time limit) after one step. With the
// truncation bootstrap V = 1 / (1 − γ); treating the time limit as terminal would give 1.
class TruncationEnv : public ProbeEnv {
 public:
  explicit TruncationEnv(int n) : ProbeEnv(n, 1, 1) {}
 protected:
  void begin(int i) override { obs_(0, i) = 0.0; }
  double transition(int, const Eigen::VectorXd&, bool&, bool& trunc) override {
    trunc = true;
    return 1.0;
  }
};

// A small control task: a 2-D point mass (obs: x, y, vx, vy) pushed by a force a ∈ [−1, 1]²,
// starting at rest at a uniform random position in [−1, 1]²; reward −‖p‖² per step; 50-step
// episodes ended by the time limit (truncation).
class PointMassEnv : public ProbeEnv {
 public:
  static constexpr int kEpisodeSteps = 50;
  static constexpr double kDt = 0.1;
  explicit PointMassEnv(int n) : ProbeEnv(n, 4, 2) {}
 protected:
  void begin(int i) override {
    obs_(0, i) = rngs_[i].uniform(-1.0, 1.0);
    obs_(1, i) = rngs_[i].uniform(-1.0, 1.0);
    obs_(2, i) = obs_(3, i) = 0.0;
  }
  double transition(int i, const Eigen::VectorXd& a, bool&, bool& trunc) override {
    for (int d = 0; d < 2; ++d) {
      obs_(2 + d, i) += 2.0 * a[d] * kDt;
      obs_(d, i) += obs_(2 + d, i) * kDt;
    }
    trunc = t_[i] + 1 >= kEpisodeSteps;
    return -(obs_(0, i) * obs_(0, i) + obs_(1, i) * obs_(1, i));
  }
};

}  // namespace selfmodel::test
