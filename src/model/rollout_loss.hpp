#pragma once
// Private: the multi-step (unrolled, "rollout") loss of a deterministic self-model member and
// the held-out open-loop error used to select members (docs/self-model.md, "Multi-step fits").
//
// From a real state s_t the member is fed its own predictions with the real actions:
//   x_h = norm_in([ŝ_h; a_{t+h}]),  ŝ_{h+1} = ŝ_h + μ_Δ + σ_Δ ⊙ net(x_h),  ŝ_0 = s_t,
// and the loss is L = Σ_h ρ^(h−1) Σ_b m_{b,h} ‖(ŝ_h − s_{t+h}) / σ_Δ‖² / (S · B · Σ_h ρ^(h−1)),
// where the mask m_{b,h} is 1 while step h of window b lies in the window's episode. With H = 1
// this is the one-step MSE of the normalised Δs. Gradients by backpropagation through time
// (every step's Jacobian through the normalisers and the network). Templates on the network's
// scalar: float for fitting, double for the finite-difference checks.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "selfmodel/core/rng.hpp"
#include "selfmodel/model/dataset.hpp"
#include "selfmodel/nn/mlp.hpp"
#include "selfmodel/nn/running_mean_std.hpp"

namespace selfmodel::rollout {

/// A dataset in the units of the rollout loss: raw states, next states and actions, the
/// normalised inputs of every transition, and per transition the number of transitions left in
/// its episode (itself included), which bounds the steps a window starting there may take.
template <typename T>
struct RolloutData {
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  Matrix states, next_states;           // S × N (raw units)
  Matrix inputs;                        // (S+A) × N: norm_in([s; a]) of each transition
  std::vector<std::int32_t> remaining;  // N
  Eigen::Index size() const { return states.cols(); }
};

/// The normalisers as vectors of T: norm_in's state part, and the Δs normaliser.
template <typename T>
struct Normalisers {
  using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  Vector state_mean, state_inv_std;              // S
  Vector delta_mean, delta_std, delta_inv_std;   // S
  static Normalisers from(const RunningMeanStd& input, const RunningMeanStd& target, int state_dim);
};

/// RolloutData of `d`; `inputs` ((S+A) × N) are its normalised inputs as the one-step fit
/// computes them (norm_in in double, then cast), so that step 1 of a window sees exactly the
/// one-step fit's input.
template <typename T>
RolloutData<T> make_rollout_data(const Dataset& d, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>& inputs);

/// Scratch of windows of up to `horizon` steps and `max_batch` windows: one MlpWorkspace per
/// step (the activations backpropagation through time needs) and the state buffers. Sized once;
/// rollout_loss and open_loop_error do not allocate.
template <typename T>
struct RolloutWorkspace {
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  RolloutWorkspace(const MlpSpec& spec, int state_dim, int horizon, Eigen::Index max_batch);
  int horizon = 1, state_dim = 0;
  Eigen::Index max_batch = 0;
  std::vector<MlpWorkspace<T>> ws;  // one per step
  std::vector<Matrix> s_hat;        // ŝ_0 … ŝ_H, S × B each
  std::vector<Matrix> err;          // step errors (ŝ_h − s_h)/σ_Δ, masked, S × B each
  Matrix x, g, dy, dx;              // inputs, dL/dŝ, dL/dy, dL/dx
};

/// The H-step loss (file comment) of `net` on the windows starting at the transitions
/// starts[0..batch) of `data` (batch ≤ ws.max_batch, horizon ≤ ws.horizon), step weights
/// decay^(h−1). Adds dL/dparams to `grad` (not zeroed). With input_noise > 0, N(0, input_noise²)
/// drawn from `rng` is added to every normalised input entry of every step (treated as a
/// constant by the gradient). Returns L.
template <typename T>
double rollout_loss(const Mlp<T>& net, const RolloutData<T>& data, const Normalisers<T>& norm,
                    const std::int64_t* starts, Eigen::Index batch, int horizon, double decay, double input_noise,
                    Rng* rng, RolloutWorkspace<T>& ws, Eigen::Ref<Eigen::Matrix<T, Eigen::Dynamic, 1>> grad);

/// Mean over windows (starting at every `stride`-th transition) and steps h = 1..H (masked at
/// episode ends) of ‖(ŝ_h − s_h)/σ_Δ‖² / S: the held-out open-loop error that selects members
/// when model.selection_horizon = H > 1. Uniform step weights.
template <typename T>
double open_loop_error(const Mlp<T>& net, const RolloutData<T>& data, const Normalisers<T>& norm, int horizon,
                       int stride, RolloutWorkspace<T>& ws);

}  // namespace selfmodel::rollout
