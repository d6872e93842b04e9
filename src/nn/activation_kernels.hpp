// The activation kernels, included once per instruction set by src/nn/kernels_<isa>.cpp (see
// gemm_kernels.hpp for the rules: internal linkage or the SELFMODEL_KERNEL_ISA namespace, no C++
// library templates; the <immintrin.h> intrinsics are always inlined and never emitted).
//
// The values are Eigen 3.4's (what Mlp computed before these kernels): tanh<float> is Eigen's
// rational approximation (generic_fast_tanh_float), exp is Eigen's Cephes polynomial
// (pexp_float / pexp_double), written here as the same sequence of operations so that every
// value, including where the compiler fuses a multiply and an add, is the same bit for bit
// (tests/nn/activation_test.cpp compares with Eigen). One difference: Eigen computes the last
// n mod (vector width) values with libm's scalar exp; here they go through the same polynomial
// (padded to a whole vector), so the result does not depend on the vector width. For widths
// that are multiples of 8 (every network in configs/) nothing changes.
#include <cstddef>

#include "nn/kernel_width.hpp"
#include <cstdint>

#if defined(__AVX__) || defined(__AVX512F__)
#include <immintrin.h>
#endif

#ifndef SELFMODEL_KERNEL_ISA
#error "define SELFMODEL_KERNEL_ISA (the namespace of this instruction set's kernels)"
#endif

namespace selfmodel::nn_detail::SELFMODEL_KERNEL_ISA {
namespace act {

using Idx = std::ptrdiff_t;

constexpr int kBytes = SELFMODEL_KERNEL_VEC_BYTES;

typedef float VF __attribute__((vector_size(kBytes), aligned(4), may_alias));
typedef std::int32_t VI __attribute__((vector_size(kBytes), aligned(4), may_alias));
typedef double VD __attribute__((vector_size(kBytes), aligned(8), may_alias));
typedef std::int64_t VL __attribute__((vector_size(kBytes), aligned(8), may_alias));
constexpr int kLf = kBytes / 4;
constexpr int kLd = kBytes / 8;

// Eigen's pmin(a, b) / pmax(a, b) on x86: minps(b, a), i.e. b < a ? b : a (NaN in a is kept).
template <typename V>
inline V vmin(V a, V b) { return b < a ? b : a; }
template <typename V>
inline V vmax(V a, V b) { return b > a ? b : a; }

inline VF vfloor(VF x) {
#if defined(__AVX512F__)
  // The masked form: GCC 12 warns about the unmasked one's undefined pass-through operand.
  return (VF)_mm512_mask_roundscale_ps((__m512)x, 0xffff, (__m512)x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
#elif defined(__AVX__)
  return (VF)_mm256_floor_ps((__m256)x);
#else
  for (int i = 0; i < kLf; ++i) x[i] = __builtin_floorf(x[i]);
  return x;
#endif
}
inline VD vfloor(VD x) {
#if defined(__AVX512F__)
  return (VD)_mm512_mask_roundscale_pd((__m512d)x, 0xff, (__m512d)x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
#elif defined(__AVX__)
  return (VD)_mm256_floor_pd((__m256d)x);
#else
  for (int i = 0; i < kLd; ++i) x[i] = __builtin_floor(x[i]);
  return x;
#endif
}

inline VF splat(float v) { return VF{} + v; }
inline VD splat(double v) { return VD{} + v; }

// 2^e for integer lanes e with 2^e a normal float (e in [-126, 127]).
inline VF pow2_f(VI e) { return (VF)((e + 127) << 23); }

// Eigen's pldexp_generic for float: a · 2^e as ((a·2^b)·2^b)·2^b · 2^(e−3b), b = floor(e/4),
// e clamped to ±278 and truncated to an integer.
inline VF ldexp_f(VF a, VF exponent) {
  const VI e = __builtin_convertvector(vmin(vmax(exponent, splat(-278.0f)), splat(278.0f)), VI);
  VI b = e >> 2;
  VF c = pow2_f(b);
  VF out = a * c * c * c;
  b = e - b - b - b;
  c = pow2_f(b);
  return out * c;
}

// 2^e for integral double lanes e with 2^e a normal double (e in [-1022, 1023]). The integer
// is read from the double through the 2^52 + 2^51 bias trick (exact for integral |e| < 2^51),
// as AVX2 has no 64-bit conversion or arithmetic shift.
inline VD pow2_d(VD e) {
  const VD magic = splat(6755399441055744.0);  // 2^52 + 2^51
  return (VD)((((VL)(e + magic)) - (VL)magic + 1023) << 52);
}

// Eigen's pldexp<Packet4d> (AVX) for the exponents pexp_double produces (|e| <= 1024): the same
// four factors.
inline VD ldexp_d(VD a, VD exponent) {
  const VD ec = vmin(vmax(exponent, splat(-2099.0)), splat(2099.0));
  const VD b = vfloor(ec * 0.25);  // floor(e/4), exact
  VD c = pow2_d(b);
  VD out = a * c * c * c;
  const VD r = ec - b - b - b;  // exact: small integers
  c = pow2_d(r);
  return out * c;
}

// Whether any lane of a comparison result (0 or -1 per lane; 32- or 64-bit lanes) is set.
template <typename M>
inline bool any_lane(M mask) {
#if defined(__AVX512F__)
  return _mm512_test_epi32_mask((__m512i)mask, (__m512i)mask) != 0;  // any set bit
#elif defined(__AVX__)
  return !_mm256_testz_si256((__m256i)mask, (__m256i)mask);
#else
  for (int i = 0; i < static_cast<int>(sizeof(M) / sizeof(mask[0])); ++i)
    if (mask[i]) return true;
  return false;
#endif
}

// Eigen 3.4's pexp_float.
inline VF exp_f(VF x_in) {
  VF x = vmax(vmin(x_in, splat(88.723f)), splat(-88.723f));
  VF m = vfloor(x * splat(1.44269504088896341f) + splat(0.5f));
  VF r = m * splat(-0.693359375f) + x;
  r = m * splat(2.12194440e-4f) + r;
  VF r2 = r * r;
  VF r3 = r2 * r;
  VF y = splat(1.9875691500E-4f) * r + splat(1.3981999507E-3f);
  VF y1 = splat(4.1665795894E-2f) * r + splat(1.6666665459E-1f);
  VF y2 = r + splat(1.0f);
  y = y * r + splat(8.3334519073E-3f);
  y1 = y1 * r + splat(5.0000001201E-1f);
  y = y * r3 + y1;
  y = y * r2 + y2;
  // When every lane's 2^m is a normal float (m in [-126, 127], all finite inputs but the
  // clamped tails), y · 2^m is one multiply: it rounds the exact product once, as the last of
  // ldexp_f's four factors does (the first three are exact), so the bits are the same.
  const VI mi = __builtin_convertvector(m, VI);
  if (!any_lane((mi < -126) | (mi > 127))) return vmax(y * pow2_f(mi), x_in);
  return vmax(ldexp_f(y, m), x_in);
}

// Eigen 3.4's pexp_double.
inline VD exp_d(VD x_in) {
  VD x = vmax(vmin(x_in, splat(709.784)), splat(-709.784));
  VD fx = splat(1.4426950408889634073599) * x + splat(0.5);
  fx = vfloor(fx);
  VD tmp = fx * splat(0.693145751953125);
  VD z = fx * splat(1.42860682030941723212e-6);
  x = x - tmp;
  x = x - z;
  VD x2 = x * x;
  VD px = splat(1.26177193074810590878e-4);
  px = px * x2 + splat(3.02994407707441961300e-2);
  px = px * x2 + splat(9.99999999999999999910e-1);
  px = px * x;
  VD qx = splat(3.00198505138664455042e-6);
  qx = qx * x2 + splat(2.52448340349684104192e-3);
  qx = qx * x2 + splat(2.27265548208155028766e-1);
  qx = qx * x2 + splat(2.00000000000000000009e0);
  x = px / (qx - px);
  x = splat(2.0) * x + splat(1.0);
  // As in exp_f: one multiply by 2^fx when every lane's 2^fx is a normal double
  // (fx in [-1022, 1023]), the same single rounding as ldexp_d's last factor.
  if (!any_lane((fx < splat(-1022.0)) | (fx > splat(1023.0)))) return vmax(x * pow2_d(fx), x_in);
  return vmax(ldexp_d(x, fx), x_in);
}

// Eigen 3.4's generic_fast_tanh_float (the FMA clamp).
inline VF tanh_f(VF a_x) {
  const VF x = vmax(vmin(a_x, splat(7.99881172180175781f)), splat(-7.99881172180175781f));
  const VI abs_bits = (VI)a_x & 0x7fffffff;
  const VI tiny_mask = (VF)abs_bits < splat(0.0004f);
  const VF x2 = x * x;
  VF p = x2 * splat(-2.76076847742355e-16f) + splat(2.00018790482477e-13f);
  p = x2 * p + splat(-8.60467152213735e-11f);
  p = x2 * p + splat(5.12229709037114e-08f);
  p = x2 * p + splat(1.48572235717979e-05f);
  p = x2 * p + splat(6.37261928875436e-04f);
  p = x2 * p + splat(4.89352455891786e-03f);
  p = x * p;
  VF q = x2 * splat(1.19825839466702e-06f) + splat(1.18534705686654e-04f);
  q = x2 * q + splat(2.26843463243900e-03f);
  q = x2 * q + splat(4.89352518554385e-03f);
  const VF d = p / q;
  return tiny_mask ? x : d;
}

// Mlp's tanh for double: 1 − 2/(e^{2z} + 1) on Eigen's exp (exactly ±1 in the tails).
inline VD tanh_d(VD z) { return splat(1.0) - splat(2.0) / (exp_d(splat(2.0) * z) + splat(1.0)); }
inline VF tanh_any(VF z) { return tanh_f(z); }
inline VD tanh_any(VD z) { return tanh_d(z); }
inline VF exp_any(VF z) { return exp_f(z); }
inline VD exp_any(VD z) { return exp_d(z); }

template <typename S> struct VecOf;
template <> struct VecOf<float> { typedef VF type; static constexpr int lanes = kLf; };
template <> struct VecOf<double> { typedef VD type; static constexpr int lanes = kLd; };

// Runs f on every whole vector of n values, then once on the rest padded with zeros.
template <typename S, typename F>
inline void each_vector(Idx n, F f) {
  using V = typename VecOf<S>::type;
  constexpr int L = VecOf<S>::lanes;
  (void)sizeof(V);
  Idx i = 0;
  for (; i + L <= n; i += L) f(i, L);
  if (i < n) f(i, static_cast<int>(n - i));
}

template <typename S>
inline typename VecOf<S>::type load_n(const S* p, int count) {
  using V = typename VecOf<S>::type;
  if (count == VecOf<S>::lanes) return *reinterpret_cast<const V*>(p);
  V v = V{};
  for (int k = 0; k < count; ++k) v[k] = p[k];
  return v;
}
template <typename S>
inline void store_n(S* p, typename VecOf<S>::type v, int count) {
  using V = typename VecOf<S>::type;
  if (count == VecOf<S>::lanes) {
    *reinterpret_cast<V*>(p) = v;
    return;
  }
  for (int k = 0; k < count; ++k) p[k] = v[k];
}

// a := act(z) over n values (a may be z). act: 0 identity, 1 tanh, 2 relu, 3 silu.
template <typename S>
void forward(int act, const S* z, S* a, Idx n) {
  using V = typename VecOf<S>::type;
  switch (act) {
    case 0:
      if (a != z)
        for (Idx i = 0; i < n; ++i) a[i] = z[i];
      break;
    case 1:
      each_vector<S>(n, [&](Idx i, int c) { store_n(a + i, tanh_any(load_n(z + i, c)), c); });
      break;
    case 2:
      // Eigen's max(z, 0): 0 > z ? 0 : z (keeps −0 and NaN).
      each_vector<S>(n, [&](Idx i, int c) { store_n(a + i, vmax(load_n(z + i, c), V{}), c); });
      break;
    default:  // silu: z / (1 + e^{−z}); e^{−z} = inf gives 0, not NaN
      each_vector<S>(n, [&](Idx i, int c) {
        const V v = load_n(z + i, c);
        store_n(a + i, v / (splat(S(1)) + exp_any(-v)), c);
      });
      break;
  }
}

// delta := g ⊙ act'(z) given z and a = act(z); g and delta may alias.
template <typename S>
void backward(int act, const S* z, const S* a, const S* g, S* delta, Idx n) {
  using V = typename VecOf<S>::type;
  switch (act) {
    case 0:
      if (delta != g)
        for (Idx i = 0; i < n; ++i) delta[i] = g[i];
      break;
    case 1:
      each_vector<S>(n, [&](Idx i, int c) {
        const V av = load_n(a + i, c);
        store_n(delta + i, load_n(g + i, c) * (splat(S(1)) - av * av), c);
      });
      break;
    case 2:
      each_vector<S>(n, [&](Idx i, int c) {
        const V zv = load_n(z + i, c);
        store_n(delta + i, zv > V{} ? load_n(g + i, c) : V{}, c);
      });
      break;
    default:
      // σ(z) recomputed (a / z is unsafe at z = 0); d/dz zσ = σ(1 + z(1 − σ)).
      each_vector<S>(n, [&](Idx i, int c) {
        const V zv = load_n(z + i, c);
        const V s = splat(S(1)) / (splat(S(1)) + exp_any(-zv));
        store_n(delta + i, load_n(g + i, c) * s * (splat(S(1)) + zv * (splat(S(1)) - s)), c);
      });
      break;
  }
}

// A layer's epilogue: z[i + j·rows] += b[i], then a := act(z), over rows × n (a may be z).
// The same values as the bias add followed by forward(): one rounding for z + b, and each
// activation value depends only on its own z. With rows a whole number of vectors both happen
// in one pass over z, per vector; otherwise the bias add is a column loop and forward() runs
// on the whole block.
template <typename S>
void bias_forward(int act, Idx rows, Idx n, const S* b, S* z, S* a) {
  using V = typename VecOf<S>::type;
  constexpr int L = VecOf<S>::lanes;
  if (rows % L != 0) {
    for (Idx j = 0; j < n; ++j) {
      S* zc = z + j * rows;
      for (Idx i = 0; i < rows; ++i) zc[i] += b[i];
    }
    forward<S>(act, z, a, rows * n);
    return;
  }
  auto each = [&](auto f) {
    for (Idx j = 0; j < n; ++j)
      for (Idx i = 0; i < rows; i += L) {
        const Idx o = j * rows + i;
        const V v = *reinterpret_cast<const V*>(z + o) + *reinterpret_cast<const V*>(b + i);
        *reinterpret_cast<V*>(z + o) = v;
        f(o, v);
      }
  };
  switch (act) {
    case 0:
      each([&](Idx o, V v) {
        if (a != z) *reinterpret_cast<V*>(a + o) = v;
      });
      break;
    case 1: each([&](Idx o, V v) { *reinterpret_cast<V*>(a + o) = tanh_any(v); }); break;
    case 2: each([&](Idx o, V v) { *reinterpret_cast<V*>(a + o) = vmax(v, V{}); }); break;
    default:
      each([&](Idx o, V v) { *reinterpret_cast<V*>(a + o) = v / (splat(S(1)) + exp_any(-v)); });
      break;
  }
}

}  // namespace act

void bias_forward_f(int a, std::ptrdiff_t rows, std::ptrdiff_t n, const float* b, float* z, float* out) {
  act::bias_forward<float>(a, rows, n, b, z, out);
}
void bias_forward_d(int a, std::ptrdiff_t rows, std::ptrdiff_t n, const double* b, double* z, double* out) {
  act::bias_forward<double>(a, rows, n, b, z, out);
}
void act_forward_f(int a, const float* z, float* out, std::ptrdiff_t n) { act::forward<float>(a, z, out, n); }
void act_forward_d(int a, const double* z, double* out, std::ptrdiff_t n) { act::forward<double>(a, z, out, n); }
void act_backward_f(int a, const float* z, const float* y, const float* g, float* d, std::ptrdiff_t n) {
  act::backward<float>(a, z, y, g, d, n);
}
void act_backward_d(int a, const double* z, const double* y, const double* g, double* d, std::ptrdiff_t n) {
  act::backward<double>(a, z, y, g, d, n);
}

}  // namespace selfmodel::nn_detail::SELFMODEL_KERNEL_ISA
