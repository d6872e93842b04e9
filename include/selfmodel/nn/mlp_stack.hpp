#pragma once
/// @file
/// Several MLPs of one architecture evaluated together on one input batch (an ensemble's
/// forward pass): the first layer as one stacked product, the later layers per member on slices
/// of shared buffers. Each member's output equals its own Mlp::forward bit for bit.
#include <vector>

#include "selfmodel/nn/mlp.hpp"

namespace selfmodel {

template <typename Scalar>
class MlpStack;

/// Buffers of MlpStack::forward for batches up to a size (one per thread); allocates only when
/// a larger batch or another stack shape is seen.
template <typename Scalar>
class MlpStackWorkspace {
 public:
  MlpStackWorkspace() = default;

 private:
  friend class MlpStack<Scalar>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  Eigen::Index max_batch_ = 0;
  std::vector<int> layout_;  // K, then the spec's widths, the layout the offsets are for
  Vector buf_;
  std::vector<Eigen::Index> z_off_, a_off_;  // per layer: (K·width) × batch
  Eigen::Index scratch_off_ = 0;
};

/// K networks of one MlpSpec (copied in; immutable, shareable between threads with one
/// workspace each).
template <typename Scalar>
class MlpStack {
 public:
  /// Column-major matrix of Scalar.
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  /// Read-only view of the stacked outputs.
  using ConstMatrixMap = Eigen::Map<const Matrix>;
  /// An input batch (in × n, whole columns).
  using ConstMatrixRef = Eigen::Ref<const Matrix>;

  /// An empty stack (size() == 0).
  MlpStack() = default;
  /// Copies the weights of `members` (at least one, all of one spec; ConfigError otherwise).
  explicit MlpStack(const std::vector<Mlp<Scalar>>& members);

  /// Number of networks K.
  int size() const { return k_; }
  /// The shared architecture.
  const MlpSpec& spec() const { return spec_; }

  /// Every member's output for X (input_dim × n, n ≥ 1): a (K·output_dim) × n view into `ws`
  /// (member k in rows k·output_dim … (k+1)·output_dim − 1), valid until the next forward() on
  /// ws. Bit for bit member k's Mlp::forward(X). ConfigError on a shape mismatch or an empty
  /// stack.
  ConstMatrixMap forward(const ConstMatrixRef& X, MlpStackWorkspace<Scalar>& ws) const;

 private:
  void prepare(MlpStackWorkspace<Scalar>& ws, Eigen::Index n) const;
  int k_ = 0;
  MlpSpec spec_;
  Matrix w0_;                                   // (K·h1) × in: the members' first layers stacked
  std::vector<Eigen::Matrix<Scalar, Eigen::Dynamic, 1>> b_;  // per layer l: the members' b_l stacked (K·out_l)
  std::vector<Mlp<Scalar>> members_;            // layers 1… read from here
};

extern template class MlpStackWorkspace<float>;
extern template class MlpStackWorkspace<double>;
extern template class MlpStack<float>;
extern template class MlpStack<double>;

}  // namespace selfmodel
