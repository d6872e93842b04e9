#pragma once
/// @file
/// Running per-channel mean and variance of a vector stream (observation/state normaliser),
/// with the normalisation and its backward pass.
#include <Eigen/Core>

namespace selfmodel {

class BinaryWriter;
class BinaryReader;

/// Per-channel running statistics in double precision, updated from batches with the
/// parallel (Chan et al.) combination of counts, means and M2, so the result equals a two-pass
/// computation over everything seen, whatever the batch split. Normalises as
///   y = clip((x − mean) / √(var + eps), −clip, +clip)
/// (var is the population variance; eps guards constant channels: var 0 → y = (x−mean)/√eps,
/// never NaN). Before any update mean = 0, var = 1.
class RunningMeanStd {
 public:
  /// An empty normaliser (dim 0).
  RunningMeanStd() = default;
  /// `dim` channels; eps > 0; clip > 0 clips normalised values to ±clip, clip = 0 disables.
  /// ConfigError on bad eps/clip.
  explicit RunningMeanStd(Eigen::Index dim, double eps = 1e-8, double clip = 0.0);

  /// Channels.
  Eigen::Index dim() const { return mean_.size(); }
  /// Adds a batch X (dim × n, one sample per column); a no-op when frozen or n = 0.
  /// std::invalid_argument on a row mismatch. Does not allocate.
  void update(const Eigen::Ref<const Eigen::MatrixXd>& X);
  /// As update() for a float batch (dim × n).
  void update(const Eigen::Ref<const Eigen::MatrixXf>& X);

  /// Stops (true) or resumes (false) updating, e.g. after the self-model's training data is
  /// fixed or for evaluation.
  void set_frozen(bool frozen) { frozen_ = frozen; }
  /// True if update() is ignored (statistics fixed).
  bool frozen() const { return frozen_; }

  /// Running mean (dim).
  const Eigen::VectorXd& mean() const { return mean_; }
  /// Running population variance (dim).
  const Eigen::VectorXd& var() const { return var_; }
  /// √(var + eps) (dim), the divisor used by normalize().
  Eigen::VectorXd stddev() const { return (var_.array() + eps_).sqrt().matrix(); }
  /// Number of samples seen (double, as the Chan update needs).
  double count() const { return count_; }
  /// Variance floor added before the square root.
  double eps() const { return eps_; }
  /// Normalised values are clipped to ±clip (0 = no clip).
  double clip() const { return clip_; }
  /// Sets the statistics directly (e.g. from a dataset's precomputed moments).
  void set_stats(const Eigen::Ref<const Eigen::VectorXd>& mean,
                 const Eigen::Ref<const Eigen::VectorXd>& var, double count);

  /// Y = normalize(X) (dim × n each; Y may alias X). Float or double. No allocation.
  void normalize(const Eigen::Ref<const Eigen::MatrixXf>& X, Eigen::Ref<Eigen::MatrixXf> Y) const;
  /// As normalize() for double batches (dim × n).
  void normalize(const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> Y) const;
  /// X = Y · √(var + eps) + mean, the inverse of normalize() where nothing was clipped (e.g. to
  /// map a network's normalised prediction back to physical units).
  void denormalize(const Eigen::Ref<const Eigen::MatrixXf>& Y, Eigen::Ref<Eigen::MatrixXf> X) const;
  /// As denormalize() for double batches (dim × n).
  void denormalize(const Eigen::Ref<const Eigen::MatrixXd>& Y, Eigen::Ref<Eigen::MatrixXd> X) const;
  /// Backward of normalize() w.r.t. its input (the Jacobian is diagonal): dX = dY / √(var+eps)
  /// where |normalised x| < clip (or clip disabled), 0 where it was clipped. X is the raw input
  /// given to normalize(). dX may alias dY.
  void backward(const Eigen::Ref<const Eigen::MatrixXf>& X, const Eigen::Ref<const Eigen::MatrixXf>& dY,
                Eigen::Ref<Eigen::MatrixXf> dX) const;
  /// As backward() for double batches (dim × n).
  void backward(const Eigen::Ref<const Eigen::MatrixXd>& X, const Eigen::Ref<const Eigen::MatrixXd>& dY,
                Eigen::Ref<Eigen::MatrixXd> dX) const;

  /// Appends dim, count, eps, clip, frozen, mean and var (all double) to `w`.
  void write(BinaryWriter& w) const;
  /// Reads what write() wrote; FormatError (naming the source) on bad or truncated data.
  static RunningMeanStd read(BinaryReader& r);

  /// Exact equality of all fields (for tests of save/load).
  friend bool operator==(const RunningMeanStd& a, const RunningMeanStd& b) {
    return a.mean_ == b.mean_ && a.var_ == b.var_ && a.count_ == b.count_ && a.eps_ == b.eps_ &&
           a.clip_ == b.clip_ && a.frozen_ == b.frozen_;
  }

 private:
  template <typename M>
  void update_impl(const M& X);
  void refresh();
  Eigen::VectorXd mean_, var_;
  Eigen::VectorXd inv_std_;               // 1 / √(var + eps), cached for normalize()
  Eigen::VectorXd batch_mean_, batch_m2_;  // scratch so update() does not allocate
  double count_ = 0.0;
  double eps_ = 1e-8;
  double clip_ = 0.0;
  bool frozen_ = false;
};

}  // namespace selfmodel
