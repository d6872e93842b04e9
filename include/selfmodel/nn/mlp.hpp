#pragma once
/// @file
/// Multi-layer perceptron with hand-written backpropagation, used by the self-model and PPO.
///
/// Layout: a batch is a features × batch matrix, column-major (one sample per column), and
/// layer l computes Z_l = W_l · A_{l-1} + b_l 1ᵀ, A_l = act(Z_l) with W_l of shape out × in,
/// so each layer is one GEMM. All parameters live in one flat vector, per layer W_l (out × in,
/// column-major) followed by b_l (out); Adam, gradient clipping, save/load and gradient checks
/// work on that flat vector, and gradients use the same layout. Mutable per-call state
/// (activations, pre-activations, deltas, GEMM scratch) lives in an MlpWorkspace sized once
/// for a maximum batch: forward() and backward() do not allocate.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace selfmodel {

class Rng;

/// Element-wise activation functions.
enum class Activation : std::uint8_t {
  kIdentity = 0,  ///< a = z
  kTanh = 1,      ///< a = tanh(z)
  kRelu = 2,      ///< a = max(z, 0); derivative taken as 0 at z = 0
  kSilu = 3,      ///< a = z·σ(z) (swish)
};

/// "identity", "tanh", "relu" or "silu".
const char* activation_name(Activation a);
/// Parses an activation_name(); throws ConfigError listing the allowed names otherwise.
Activation parse_activation(std::string_view name);
/// The YAML names of the activations (core/config.hpp's EnumNames<Activation>, found by ADL
/// when an options struct visits an Activation field): identity, tanh, relu, silu.
const std::vector<std::pair<Activation, std::string>>& enum_names(Activation);

/// Architecture of an Mlp: layer widths and activations. Cheap to copy and compare.
struct MlpSpec {
  /// Widths [input, hidden..., output]; at least 2 entries, each ≥ 1.
  std::vector<int> sizes;
  /// Activation after every hidden layer.
  Activation hidden = Activation::kTanh;
  /// Activation after the output layer.
  Activation output = Activation::kIdentity;

  MlpSpec() = default;
  /// Layer widths `sizes_` (input first, output last) and the hidden and output activations.
  MlpSpec(std::vector<int> sizes_, Activation hidden_ = Activation::kTanh,
          Activation output_ = Activation::kIdentity)
      : sizes(std::move(sizes_)), hidden(hidden_), output(output_) {}

  /// Throws ConfigError naming the bad field (fewer than 2 sizes, a size < 1, an unknown
  /// activation value, or more than 2^31 parameters).
  void validate() const;
  /// Number of affine layers (sizes.size() - 1).
  int num_layers() const { return static_cast<int>(sizes.size()) - 1; }
  /// Input width (sizes.front()).
  int input_dim() const { return sizes.front(); }
  /// Output width (sizes.back()).
  int output_dim() const { return sizes.back(); }
  /// Activation applied after layer l (hidden for l < num_layers()-1, output for the last).
  Activation activation(int layer) const {
    return layer + 1 == num_layers() ? output : hidden;
  }
  /// Total number of parameters: Σ out·in + out.
  Eigen::Index num_params() const;
  /// Offset of W_l in the flat parameter vector; b_l follows at weight_offset(l) + out·in.
  Eigen::Index weight_offset(int layer) const;
  /// Offset of b_l in the flat parameter vector.
  Eigen::Index bias_offset(int layer) const;
  /// Human-readable form, e.g. "50-256-256-40 relu/identity".
  std::string to_string() const;

  /// Same sizes and activations.
  friend bool operator==(const MlpSpec& a, const MlpSpec& b) {
    return a.sizes == b.sizes && a.hidden == b.hidden && a.output == b.output;
  }
  /// Not operator==.
  friend bool operator!=(const MlpSpec& a, const MlpSpec& b) { return !(a == b); }
};

template <typename Scalar>
class Mlp;

/// Per-caller mutable state of an Mlp: inputs, pre-activations and activations of the last
/// forward(), backprop buffers and GEMM scratch, all in one allocation made by resize(). One
/// workspace per thread; any number of workspaces can share one (const) Mlp.
template <typename Scalar>
class MlpWorkspace {
 public:
  /// An empty workspace; call resize() before use.
  MlpWorkspace() = default;
  /// Sized for `spec` and batches of up to `max_batch` (≥ 1) samples.
  MlpWorkspace(const MlpSpec& spec, Eigen::Index max_batch) { resize(spec, max_batch); }

  /// (Re)allocates for `spec` and up to `max_batch` samples. The only allocating call.
  void resize(const MlpSpec& spec, Eigen::Index max_batch);
  /// Largest batch forward() accepts.
  Eigen::Index max_batch() const { return max_batch_; }
  /// Batch size of the last forward() (0 before any).
  Eigen::Index batch() const { return batch_; }
  /// True if laid out for exactly this spec (widths and activations); forward() re-lays out
  /// (allocates) otherwise.
  bool fits(const MlpSpec& spec) const;

 private:
  friend class Mlp<Scalar>;
  /// Column vector of Scalar.
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  std::vector<int> sizes_;
  Eigen::Index max_batch_ = 0;
  Eigen::Index batch_ = 0;
  bool have_forward_ = false;
  Vector buf_;
  // Offsets into buf_: input copy, then per layer z_l and a_l (a_l == z_l for identity),
  // two delta buffers (max width × max_batch) and the GEMM scratch.
  Eigen::Index input_off_ = 0;
  std::vector<Eigen::Index> z_off_, a_off_;
  Eigen::Index delta_off_[2] = {0, 0};
  Eigen::Index scratch_off_ = 0;
  std::vector<Activation> acts_;  // activations the offsets were laid out for
};

/// Initialisation schemes.
enum class MlpInit : std::uint8_t {
  kDefault = 0,     ///< PyTorch nn.Linear: W, b ~ U(-1/√fan_in, 1/√fan_in)
  kOrthogonal = 1,  ///< W = gain_l · orthogonal (as torch.nn.init.orthogonal_), b = 0
};

/// The network: a spec and its flat parameter vector. Immutable during forward/backward, so
/// it can be shared by several threads, each with its own MlpWorkspace.
template <typename Scalar>
class Mlp {
 public:
  /// Column-major matrix of Scalar (one sample per column).
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  /// Column vector of Scalar.
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  /// A weight matrix viewed inside the flat parameter vector.
  using MatrixMap = Eigen::Map<Matrix>;
  /// Read-only MatrixMap.
  using ConstMatrixMap = Eigen::Map<const Matrix>;
  /// A bias or the whole parameter vector viewed in place.
  using VectorMap = Eigen::Map<Vector>;
  /// Read-only VectorMap.
  using ConstVectorMap = Eigen::Map<const Vector>;
  /// Column-major matrix argument with unit inner stride (a Matrix, a Map, or a block of
  /// whole columns such as X.middleCols(i, n)) — passed without a copy.
  using ConstMatrixRef = Eigen::Ref<const Matrix>;
  /// Writable reference to a batch (an output argument).
  using MatrixRef = Eigen::Ref<Matrix>;

  /// An empty network (num_params() == 0); assign or load one before use.
  Mlp() = default;
  /// A network of this spec (validated, ConfigError if bad) with all parameters zero.
  explicit Mlp(MlpSpec spec);
  /// A network of this spec with init_default(rng).
  Mlp(MlpSpec spec, Rng& rng);

  /// The architecture.
  const MlpSpec& spec() const { return spec_; }
  /// Length of the flat parameter (and gradient) vector.
  Eigen::Index num_params() const { return params_.size(); }

  /// Flat parameters [W_0, b_0, W_1, b_1, ...]; writable (the size is fixed).
  VectorMap params() { return VectorMap(params_.data(), params_.size()); }
  /// All parameters, read-only (see the non-const overload).
  ConstVectorMap params() const { return ConstVectorMap(params_.data(), params_.size()); }
  /// Copies a flat vector of num_params() values in (ConfigError on a size mismatch).
  void set_params(const Eigen::Ref<const Vector>& p);
  /// View of W_l (out × in) inside params().
  MatrixMap weight(int layer);
  /// Weight matrix of `layer`, read-only (see the non-const overload).
  ConstMatrixMap weight(int layer) const;
  /// View of b_l (out) inside params().
  VectorMap bias(int layer);
  /// Bias of `layer`, read-only (see the non-const overload).
  ConstVectorMap bias(int layer) const;

  /// PyTorch nn.Linear default: W_l and b_l ~ U(±1/√in_l), drawn layer by layer (W then b,
  /// column-major) from `rng`.
  void init_default(Rng& rng);
  /// Orthogonal W_l scaled by gains[l] (one gain per layer, e.g. √2 for hidden ReLU/tanh
  /// layers and 0.01 for a policy head), biases zero. ConfigError if gains.size() !=
  /// num_layers().
  void init_orthogonal(Rng& rng, const std::vector<double>& gains);
  /// Dispatches to init_default or init_orthogonal (gains used only by the latter).
  void init(MlpInit scheme, Rng& rng, const std::vector<double>& gains = {});

  /// Forward pass. X: input_dim × n with 1 ≤ n ≤ ws.max_batch(); ws must fit spec() (see
  /// MlpWorkspace::fits; resized automatically if it does not — the only case that
  /// allocates). Returns the output (output_dim × n), a view into ws valid until the next
  /// forward() on ws. Stores what backward() needs in ws. ConfigError on a shape mismatch.
  ConstMatrixMap forward(const ConstMatrixRef& X, MlpWorkspace<Scalar>& ws) const;

  /// Backward pass for the last forward() on `ws`. dY: output_dim × n, the gradient of the
  /// loss w.r.t. the output (include any 1/n of a mean loss there). Adds dLoss/dparams to
  /// `grad` (size num_params(), same layout as params(); not zeroed here, so several losses
  /// or ensemble members can accumulate). ws's activations are not changed, but its delta
  /// buffers are, so call backward at most once per forward if you rely on dX equality.
  void backward(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY,
                Eigen::Ref<Vector> grad) const;
  /// As above and also writes dLoss/dX (input_dim × n) into dX (overwritten, not added).
  void backward(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY, Eigen::Ref<Vector> grad,
                MatrixRef dX) const;
  /// Only dLoss/dX (input_dim × n), no parameter gradient (e.g. gradients through a frozen
  /// model).
  void backward_input(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY, MatrixRef dX) const;

  /// Convenience: output for X with a temporary workspace (allocates; for tests and tools).
  Matrix predict(const ConstMatrixRef& X) const;

  /// The same network in another precision (parameters rounded/extended).
  template <typename Other>
  Mlp<Other> cast() const {
    Mlp<Other> out(spec_);
    out.set_params(params_.template cast<Other>());
    return out;
  }

 private:
  void backward_impl(MlpWorkspace<Scalar>& ws, const ConstMatrixRef& dY, Scalar* grad,
                     Scalar* dX, Eigen::Index ldx) const;
  MlpSpec spec_;
  Vector params_;
};

extern template class MlpWorkspace<float>;
extern template class MlpWorkspace<double>;
extern template class Mlp<float>;
extern template class Mlp<double>;

}  // namespace selfmodel
