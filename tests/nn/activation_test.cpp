// The activation kernels (nn/activation_kernels.hpp): the same bits as Eigen 3.4's expressions
// that Mlp used before them, and the same bits in the baseline and AVX-512 variants.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include "nn/kernels.hpp"
#include "selfmodel/core/rng.hpp"
#include "selfmodel/nn/mlp.hpp"

namespace {

using selfmodel::Activation;
using selfmodel::nn_detail::KernelIsa;
using selfmodel::nn_detail::KernelTable;
using Eigen::Index;

// Mlp's activations before the kernels of nn/activation_kernels.hpp, verbatim (Eigen 3.4).
template <typename Scalar>
void eigen_forward(Activation act, const Scalar* z, Scalar* a, Index n) {
  using Arr = Eigen::Array<Scalar, Eigen::Dynamic, 1>;
  Eigen::Map<const Arr> Z(z, n);
  Eigen::Map<Arr> A(a, n);
  switch (act) {
    case Activation::kIdentity:
      if (a != z) A = Z;
      break;
    case Activation::kTanh:
      if constexpr (std::is_same_v<Scalar, double>) {
        // Eigen 3.4 vectorises tanh for float only; libm's scalar tanh took ~60 % of a PPO
        // update. 1 − 2/(e^{2z} + 1) uses Eigen's vectorised double exp; absolute error
        // ~1e-16, exactly ±1 in the tails (e^{2z} = inf → 1, 0 → −1).
        A = Scalar(1) - Scalar(2) / ((Scalar(2) * Z).exp() + Scalar(1));
      } else {
        A = Z.tanh();  // Eigen's vectorised float tanh
      }
      break;
    case Activation::kRelu: A = Z.max(Scalar(0)); break;
    case Activation::kSilu: A = Z / (Scalar(1) + (-Z).exp()); break;  // exp(-z)=inf → 0, not NaN
  }
}

// delta := g ⊙ act'(z) given z and a = act(z); g and delta may alias.
template <typename Scalar>
void eigen_backward(Activation act, const Scalar* z, const Scalar* a, const Scalar* g,
                         Scalar* delta, Index n) {
  using Arr = Eigen::Array<Scalar, Eigen::Dynamic, 1>;
  Eigen::Map<const Arr> Z(z, n), A(a, n), G(g, n);
  Eigen::Map<Arr> D(delta, n);
  switch (act) {
    case Activation::kIdentity:
      if (delta != g) D = G;
      break;
    case Activation::kTanh: D = G * (Scalar(1) - A * A); break;
    case Activation::kRelu: D = (Z > Scalar(0)).select(G, Scalar(0)); break;
    case Activation::kSilu: {
      // σ = a / z is unsafe at z = 0; recompute σ(z). d/dz zσ = σ(1 + z(1 − σ)).
      // A lazy expression (no temporary array, so no allocation); exp is evaluated twice.
      const auto s = (Scalar(1) + (-Z).exp()).inverse();
      D = G * s * (Scalar(1) + Z * (Scalar(1) - s));
      break;
    }
  }
}


constexpr Activation kActs[] = {Activation::kIdentity, Activation::kTanh, Activation::kRelu, Activation::kSilu};

void run(const KernelTable& t, Activation act, const float* z, float* a, Index n) {
  t.act_forward_f(static_cast<int>(act), z, a, n);
}
void run(const KernelTable& t, Activation act, const double* z, double* a, Index n) {
  t.act_forward_d(static_cast<int>(act), z, a, n);
}
void run_back(const KernelTable& t, Activation act, const float* z, const float* a, const float* g, float* d,
              Index n) {
  t.act_backward_f(static_cast<int>(act), z, a, g, d, n);
}
void run_back(const KernelTable& t, Activation act, const double* z, const double* a, const double* g,
              double* d, Index n) {
  t.act_backward_d(static_cast<int>(act), z, a, g, d, n);
}

// Bits of x, with every NaN mapped to one pattern (NaN payloads are not compared).
template <typename S>
std::uint64_t bits(S x) {
  if (std::isnan(x)) return ~std::uint64_t{0};
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof(S));
  return b;
}

template <typename S>
void expect_same(const std::vector<S>& want, const std::vector<S>& got, const std::vector<S>& z, const char* what,
                 Activation act) {
  ASSERT_EQ(want.size(), got.size());
  for (std::size_t i = 0; i < want.size(); ++i)
    ASSERT_EQ(bits(want[i]), bits(got[i]))
        << what << " " << selfmodel::activation_name(act) << " at z = " << z[i] << " (index " << i
        << "): expected " << want[i] << ", got " << got[i];
}

// Inputs: a dense grid over the range where the activations vary, random values over many
// magnitudes, and the special values.
template <typename S>
std::vector<S> inputs(std::size_t n_random) {
  std::vector<S> z;
  for (int i = -200000; i <= 200000; ++i) z.push_back(static_cast<S>(i) * S(1e-4));
  selfmodel::Rng rng(11);
  for (std::size_t i = 0; i < n_random; ++i)
    z.push_back(static_cast<S>(rng.normal() * std::pow(10.0, rng.uniform(-8.0, 3.2))));
  for (S v : {S(0), -S(0), std::numeric_limits<S>::infinity(), -std::numeric_limits<S>::infinity(),
              std::numeric_limits<S>::min(), std::numeric_limits<S>::denorm_min(), S(88.7), S(-88.7), S(709.7),
              S(-709.7), S(1e30), S(-1e30), S(0.0004), S(-0.0004), std::numeric_limits<S>::quiet_NaN()})
    z.push_back(v);
  // Every 1e-3 over |z| in [86, 89.5]: where exp's 2^m leaves the normal range (m = ±126..128).
  for (int i = 0; i <= 3500; ++i) {
    z.push_back(S(86) + static_cast<S>(i) * S(1e-3));
    z.push_back(-(S(86) + static_cast<S>(i) * S(1e-3)));
  }
  if constexpr (std::is_same_v<S, double>)  // the same for the double exp: |z| in [705, 710.5]
    for (int i = 0; i <= 5500; ++i) {
      z.push_back(705.0 + i * 1e-3);
      z.push_back(-(705.0 + i * 1e-3));
    }
  while (z.size() % 64 != 0) z.push_back(S(0.5));  // whole vectors, as every width in configs/
  return z;
}

template <typename S>
void check_against_eigen(const KernelTable& t) {
  const std::vector<S> z = inputs<S>(400000);
  const Index n = static_cast<Index>(z.size());
  std::vector<S> g(z.size());
  selfmodel::Rng rng(5);
  for (S& v : g) v = static_cast<S>(rng.normal());
  for (Activation act : kActs) {
    std::vector<S> want(z.size()), got(z.size());
    eigen_forward(act, z.data(), want.data(), n);
    run(t, act, z.data(), got.data(), n);
    expect_same(want, got, z, "forward", act);
    std::vector<S> dwant(z.size()), dgot(z.size());
    eigen_backward(act, z.data(), want.data(), g.data(), dwant.data(), n);
    run_back(t, act, z.data(), want.data(), g.data(), dgot.data(), n);
    expect_same(dwant, dgot, z, "backward", act);
  }
}

TEST(ActivationKernels, BaselineEqualsEigen) {
  check_against_eigen<float>(*selfmodel::nn_detail::kernels_baseline());
  check_against_eigen<double>(*selfmodel::nn_detail::kernels_baseline());
}

TEST(ActivationKernels, Avx512EqualsEigen) {
  if (!selfmodel::nn_detail::kernel_isa_available(KernelIsa::kAvx512))
    GTEST_SKIP() << "this CPU (or build) has no AVX-512 kernels";
  check_against_eigen<float>(*selfmodel::nn_detail::kernels_avx512());
  check_against_eigen<double>(*selfmodel::nn_detail::kernels_avx512());
}

// Lengths that are not whole vectors: the variants agree with each other (the last values go
// through the same polynomial, padded), in place too.
template <typename S>
void check_variants_agree_on_ragged_lengths() {
  const KernelTable& base = *selfmodel::nn_detail::kernels_baseline();
  const KernelTable& wide = *selfmodel::nn_detail::kernels_avx512();
  selfmodel::Rng rng(3);
  for (Index n : {1, 3, 7, 9, 15, 17, 31, 33, 100, 1001}) {
    std::vector<S> z(static_cast<std::size_t>(n)), g(z.size());
    for (S& v : z) v = static_cast<S>(rng.normal() * 4);
    for (S& v : g) v = static_cast<S>(rng.normal());
    for (Activation act : kActs) {
      std::vector<S> a0(z.size()), a1 = z, d0(z.size()), d1 = g;
      run(base, act, z.data(), a0.data(), n);
      run(wide, act, a1.data(), a1.data(), n);  // in place
      expect_same(a0, a1, z, "forward (ragged)", act);
      run_back(base, act, z.data(), a0.data(), g.data(), d0.data(), n);
      run_back(wide, act, z.data(), a0.data(), d1.data(), d1.data(), n);  // g and delta alias
      expect_same(d0, d1, z, "backward (ragged)", act);
    }
  }
}

TEST(ActivationKernels, VariantsAgreeOnRaggedLengths) {
  if (!selfmodel::nn_detail::kernel_isa_available(KernelIsa::kAvx512))
    GTEST_SKIP() << "this CPU (or build) has no AVX-512 kernels";
  check_variants_agree_on_ragged_lengths<float>();
  check_variants_agree_on_ragged_lengths<double>();
}

}  // namespace

namespace {

// The fused layer epilogue (bias add, then the activation) against the two steps it replaced:
// Eigen's column-wise bias add and the variant's own act_forward, bit for bit, on row counts
// that are whole vectors of both variants (fused path) and that are not (two-pass path).
template <typename S>
void check_bias_forward(const KernelTable& t) {
  selfmodel::Rng rng(9);
  for (Index rows : {1, 5, 8, 16, 21, 32, 64, 256})
    for (Index n : {1, 3, 64}) {
      Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> z0(rows, n);
      Eigen::Matrix<S, Eigen::Dynamic, 1> b(rows);
      for (Index j = 0; j < z0.size(); ++j) z0.data()[j] = static_cast<S>(rng.normal() * 3);
      for (Index i = 0; i < rows; ++i) b[i] = static_cast<S>(rng.normal());
      for (Activation act : kActs) {
        auto z_want = z0;
        z_want.colwise() += b;
        std::vector<S> zw(z_want.data(), z_want.data() + z_want.size()), a_want(zw.size());
        run(t, act, zw.data(), a_want.data(), static_cast<Index>(zw.size()));
        for (bool in_place : {false, true}) {
          std::vector<S> z(z0.data(), z0.data() + z0.size()), a(z.size());
          S* out = in_place ? z.data() : a.data();
          if constexpr (std::is_same_v<S, float>)
            t.bias_forward_f(static_cast<int>(act), rows, n, b.data(), z.data(), out);
          else
            t.bias_forward_d(static_cast<int>(act), rows, n, b.data(), z.data(), out);
          if (!in_place) expect_same(zw, z, zw, "bias add", act);
          expect_same(a_want, in_place ? z : a, zw, "bias + activation", act);
          if (::testing::Test::HasFatalFailure()) return;
        }
      }
    }
}

TEST(ActivationKernels, BiasForwardEqualsBiasAddThenActivation) {
  check_bias_forward<float>(*selfmodel::nn_detail::kernels_baseline());
  check_bias_forward<double>(*selfmodel::nn_detail::kernels_baseline());
  if (!selfmodel::nn_detail::kernel_isa_available(KernelIsa::kAvx512)) return;
  check_bias_forward<float>(*selfmodel::nn_detail::kernels_avx512());
  check_bias_forward<double>(*selfmodel::nn_detail::kernels_avx512());
}

}  // namespace
