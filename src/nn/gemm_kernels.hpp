// The GEMM kernel, included once per instruction set by src/nn/kernels_<isa>.cpp, each compiled
// with its own -march and SELFMODEL_KERNEL_ISA naming the namespace. Everything here has internal
// linkage or lives in that namespace, and no C++ library template is instantiated: an inline
// function compiled for AVX-512 in one file could otherwise be picked by the linker for every
// caller, and run on a CPU without AVX-512.
//
// Why not Eigen's product: for the 256-wide layers of the self-model, Eigen 3.4 reaches about
// 140 GFLOP/s here (48x4 micro-tile, 12 of 32 AVX-512 registers, packs both operands every
// call) and allocates its blocking buffers on the heap. This kernel uses a 48x8 tile (24
// accumulators), reads non-transposed operands in place (only W^T and ragged edges are
// packed), never allocates (the caller passes scratch). Written with GCC/Clang vector
// extensions, so the same code compiles to AVX-512, AVX2 or SSE depending on -march.
//
// Bit-identical across instruction sets: every C element is accumulated in the same order
// (its start value, then k = 0, 1, ... as fused multiply-adds, in blocks of kKc that go through
// C), whatever the vector width or tile shape; only which elements share a register
// differs.
#include <cstddef>

#include "nn/kernel_width.hpp"

#ifndef SELFMODEL_KERNEL_ISA
#error "define SELFMODEL_KERNEL_ISA (the namespace of this instruction set's kernels)"
#endif

namespace selfmodel::nn_detail::SELFMODEL_KERNEL_ISA {
namespace {

using Idx = std::ptrdiff_t;

template <typename T>
inline T min_of(T a, T b) { return b < a ? b : a; }


constexpr int kVecBytes = SELFMODEL_KERNEL_VEC_BYTES;
// Register tile: kMaxVec vectors of rows × kNr columns (24 accumulators with AVX-512).
constexpr int kMaxVec = 3;
constexpr int kNr = kVecBytes == 64 ? 8 : 4;
constexpr int kKc = 256;  // depth of one pass: an A panel (48×256 floats) streams from L2
constexpr int kMc = 192;  // rows of A packed at once (multiple of the tile height)

// aligned(sizeof(S)) makes a dereference an unaligned vector load/store; may_alias lets it
// read float/double arrays. (A memcpy into a vector went through the stack with GCC 12 when
// unaligned 256-bit loads are split, as its generic and Zen tunings do: two 16-byte stores
// and a 32-byte reload, a store-forwarding stall per load, ~15x slower GEMMs.)
template <typename S>
struct Vec {
  typedef S type __attribute__((vector_size(kVecBytes), aligned(sizeof(S)), may_alias));
};
template <typename S>
constexpr int kLanes = kVecBytes / static_cast<int>(sizeof(S));
// The integer lane type of S's size (shuffle masks).
template <typename S> struct IntOf;
template <> struct IntOf<float> { typedef int type; };
template <> struct IntOf<double> { typedef long long type; };
template <typename S>
constexpr int kMr = kMaxVec * kLanes<S>;

template <typename S>
inline typename Vec<S>::type vload(const S* p) {
  return *reinterpret_cast<const typename Vec<S>::type*>(p);
}
template <typename S>
inline void vstore(S* p, typename Vec<S>::type v) {
  *reinterpret_cast<typename Vec<S>::type*>(p) = v;
}

// C tile (NV*lanes × NR, leading dimension ldc) (+)= A(NV*lanes × kc) · B(kc × NR).
// A(i,k) is at a[i + k*aks]. B(k,j) is at b[k*ldb + j] when BT, else b[k + j*ldb]; both
// layouts are read in place, so neither activations nor their transposes need packing.
// ACC (start from C) is a template parameter: with a run-time flag GCC 12 zeroed the
// accumulators through a 1 KB stack buffer on every call.
template <typename S, int NV, int NR, bool BT, bool ACC>
void kernel(int kc, const S* __restrict a, Idx aks, const S* __restrict b, Idx ldb,
            S* __restrict c, Idx ldc) {
  using V = typename Vec<S>::type;
  constexpr int L = kLanes<S>;
  V acc[NV][NR];
  for (int j = 0; j < NR; ++j)
    for (int v = 0; v < NV; ++v) {
      if constexpr (ACC)
        acc[v][j] = vload<S>(c + j * ldc + v * L);
      else
        acc[v][j] = V{};
    }
  // One moving pointer into B and fixed column offsets (rather than one pointer per column,
  // each advanced every k).
  Idx off[NR];
  for (int j = 0; j < NR; ++j) off[j] = BT ? j : j * ldb;
  const Idx bstep = BT ? ldb : 1;
  for (int k = 0; k < kc; ++k) {
    V av[NV];
    for (int v = 0; v < NV; ++v) av[v] = vload<S>(a + v * L);
    for (int j = 0; j < NR; ++j) {
      // x - 0 is exactly x (also for -0), so this is a pure broadcast; x + 0 would not be.
      const V bb = b[off[j]] - V{};
      for (int v = 0; v < NV; ++v) acc[v][j] += av[v] * bb;
    }
    a += aks;
    b += bstep;
  }
  for (int j = 0; j < NR; ++j)
    for (int v = 0; v < NV; ++v) vstore<S>(c + j * ldc + v * L, acc[v][j]);
}

template <typename S, int NV, int NR>
void run_kernel(bool bt, int kc, const S* a, Idx aks, const S* b, Idx ldb, S* c, Idx ldc,
                bool acc) {
  if (bt) {
    if (acc)
      kernel<S, NV, NR, true, true>(kc, a, aks, b, ldb, c, ldc);
    else
      kernel<S, NV, NR, true, false>(kc, a, aks, b, ldb, c, ldc);
  } else {
    if (acc)
      kernel<S, NV, NR, false, true>(kc, a, aks, b, ldb, c, ldc);
    else
      kernel<S, NV, NR, false, false>(kc, a, aks, b, ldb, c, ldc);
  }
}

// Rows of the next register panel when `left` rows of the block remain: kMr, except that 4
// whole vectors are split 2 + 2 rather than 3 + 1 (a 64-row layer of floats with AVX-512: a
// one-vector panel has only NR accumulators, too few to hide the FMA latency). The panel
// heights change which elements share a register, not any element's order.
template <typename S>
inline int panel_rows(int left) {
  constexpr int L = kLanes<S>;
  if (left == 4 * L && kMaxVec == 3) return 2 * L;
  return min_of<int>(kMr<S>, left);
}

// In-register transpose of an L x L block (row t = r[t]): log2(L) rounds of interleaving row q
// with row q + L/2 (a perfect shuffle of the element indices; exact copies).
template <typename S>
inline void transpose_block(typename Vec<S>::type (&r)[kLanes<S>]) {
  using V = typename Vec<S>::type;
  constexpr int L = kLanes<S>;
  typedef typename IntOf<S>::type I __attribute__((vector_size(kVecBytes)));
  I lo, hi;
  for (int m = 0; m < L / 2; ++m) {
    lo[2 * m] = m;
    lo[2 * m + 1] = L + m;
    hi[2 * m] = L / 2 + m;
    hi[2 * m + 1] = L + L / 2 + m;
  }
  for (int s = 1; s < L; s *= 2) {
    V t[L];
    for (int q = 0; q < L / 2; ++q) {
      t[2 * q] = __builtin_shuffle(r[q], r[q + L / 2], lo);
      t[2 * q + 1] = __builtin_shuffle(r[q], r[q + L / 2], hi);
    }
    for (int q = 0; q < L; ++q) r[q] = t[q];
  }
}

// The packed panel of op(A) = A^T: dst[k * padded + i] = src[k + i * lda] for i < rows, zero
// for rows <= i < padded, k < kc. Whole L x L blocks go through transpose_block, the rest element
// by element (the same values either way).
template <typename S>
void pack_transposed(const S* src, Idx lda, int rows, int padded, int kc, S* dst) {
  using V = typename Vec<S>::type;
  constexpr int L = kLanes<S>;
  const int ps = padded;  // the panel's column stride
  int i0 = 0;
  for (; i0 + L <= rows; i0 += L) {
    int k0 = 0;
    for (; k0 + L <= kc; k0 += L) {
      V r[L];
      for (int t = 0; t < L; ++t) r[t] = vload<S>(src + k0 + (i0 + t) * lda);
      transpose_block<S>(r);
      for (int t = 0; t < L; ++t) vstore<S>(dst + (k0 + t) * ps + i0, r[t]);
    }
    for (; k0 < kc; ++k0)
      for (int i = i0; i < i0 + L; ++i) dst[k0 * ps + i] = src[k0 + i * lda];
  }
  for (int i = i0; i < padded; ++i) {
    if (i < rows) {
      const S* s = src + i * lda;  // contiguous along k
      for (int k = 0; k < kc; ++k) dst[k * ps + i] = s[k];
    } else {
      for (int k = 0; k < kc; ++k) dst[k * ps + i] = S(0);
    }
  }
}

template <typename Scalar>
std::size_t scratch_size() {
  // Packed A block (kMc rows rounded to the tile, kKc deep), one packed B panel, one C tile.
  constexpr int MR = kMr<Scalar>;
  return static_cast<std::size_t>((kMc + MR - 1) / MR * MR) * kKc + kKc * kNr + MR * kNr +
         2 * kLanes<Scalar>;
}

template <typename S, int NR>
void gemm_tiles(Idx M, Idx N, Idx K, const S* A, Idx lda, bool ta, const S* B, Idx ldb, bool tb,
          S* C, Idx ldc, bool accumulate, S* scratch) {
  constexpr int L = kLanes<S>;
  constexpr int MR = kMr<S>;
  S* packA = scratch;
  S* packB = packA + static_cast<Idx>((kMc + MR - 1) / MR * MR) * kKc;
  S* tile = packB + kKc * kNr;

  for (Idx pc = 0; pc < K; pc += kKc) {
    const int kc = static_cast<int>(min_of<Idx>(kKc, K - pc));
    const bool acc = accumulate || pc > 0;
    for (Idx ic = 0; ic < M; ic += kMc) {
      const int mc = static_cast<int>(min_of<Idx>(kMc, M - ic));
      // A panels whose rows are a whole number of vectors are read in place when A is not
      // transposed; W^T (the input-gradient product) and ragged row edges are packed.
      for (int ip = 0; ip < mc; ip += panel_rows<S>(mc - ip)) {
        const int rows = panel_rows<S>(mc - ip);
        if (!ta && rows % L == 0) continue;  // read in place
        // The kernel reads only the first ceil(rows / L) vectors of each packed column, so
        // only those are zero-padded (a 1-row panel, e.g. a value head, pads to L, not MR).
        const int padded = (rows + L - 1) / L * L;
        S* dst = packA + static_cast<Idx>(ip) * kc;
        if (!ta) {
          for (int k = 0; k < kc; ++k) {
            const S* src = A + (ic + ip) + (pc + k) * lda;
            S* d = dst + k * padded;
            for (int i = 0; i < rows; ++i) d[i] = src[i];
            for (int i = rows; i < padded; ++i) d[i] = S(0);
          }
        } else {
          pack_transposed<S>(A + pc + (ic + ip) * lda, lda, rows, padded, kc, dst);
        }
      }
      for (Idx jp = 0; jp < N; jp += NR) {
        const int nr = static_cast<int>(min_of<Idx>(NR, N - jp));
        const S* bpan;
        Idx bld;
        bool bt;
        if (nr == NR) {
          bt = tb;
          bld = ldb;
          bpan = tb ? B + jp + pc * ldb : B + pc + jp * ldb;
        } else {  // ragged last column panel: pack with zero padding
          for (int k = 0; k < kc; ++k)
            for (int j = 0; j < NR; ++j)
              packB[k * NR + j] =
                  j < nr ? (tb ? B[(jp + j) + (pc + k) * ldb] : B[(pc + k) + (jp + j) * ldb])
                         : S(0);
          bpan = packB;
          bld = NR;
          bt = true;
        }
        for (int ip = 0; ip < mc; ip += panel_rows<S>(mc - ip)) {
          const int mr = panel_rows<S>(mc - ip);
          const int nv = (mr + L - 1) / L;
          const bool in_place_a = !ta && mr % L == 0;
          const S* apan = in_place_a ? A + (ic + ip) + pc * lda : packA + static_cast<Idx>(ip) * kc;
          const Idx aks = in_place_a ? lda : nv * L;  // packed panels: stride = padded rows
          S* c = C + (ic + ip) + jp * ldc;
          // Full tiles write C directly; ragged ones go through a small tile buffer.
          const bool full = mr % L == 0 && nr == NR;
          S* cc = full ? c : tile;
          const Idx ldcc = full ? ldc : MR;
          if (!full && acc)
            for (int j = 0; j < nr; ++j)
              for (int i = 0; i < mr; ++i) tile[i + j * MR] = c[i + j * ldc];
          switch (nv) {
            case 1: run_kernel<S, 1, NR>(bt, kc, apan, aks, bpan, bld, cc, ldcc, acc); break;
            case 2: run_kernel<S, 2, NR>(bt, kc, apan, aks, bpan, bld, cc, ldcc, acc); break;
            default: run_kernel<S, 3, NR>(bt, kc, apan, aks, bpan, bld, cc, ldcc, acc); break;
          }
          if (!full)
            for (int j = 0; j < nr; ++j)
              for (int i = 0; i < mr; ++i) c[i + j * ldc] = tile[i + j * MR];
        }
      }
    }
  }
}

// Full-width tiles for N >= kNr; half-width ones for kNr / 2 <= N < kNr (one pass over A
// instead of one per column, e.g. the few columns each member gets in random-member mode);
// tiles exactly N wide below that (N = 1 for batch-1 inference): the accumulators stay in
// registers for the whole depth and A is read once for all N columns (column loops that
// added each k into C in memory were store-bound). The per-element order is the same on every
// path.
template <typename S>
void gemm_impl(Idx M, Idx N, Idx K, const S* A, Idx lda, bool ta, const S* B, Idx ldb, bool tb,
               S* C, Idx ldc, bool accumulate, S* scratch) {
  if (M <= 0 || N <= 0) return;
  if (K <= 0) {
    if (!accumulate)
      for (Idx j = 0; j < N; ++j) for (Idx i = 0; i < M; ++i) C[j * ldc + i] = S(0);
    return;
  }
  if (M == 1 && N > 1 && ldc == 1) {
    // A row vector (a value head): its transpose C^T = op(B)^T op(A)^T is a column whose
    // rows fill the vector lanes, instead of 1 of kLanes. Each element is the same dot
    // product in the same k order (fma(a, b, c) = fma(b, a, c) exactly).
    gemm_impl<S>(N, 1, K, B, ldb, !tb, A, lda, !ta, C, N, accumulate, scratch);
    return;
  }
  constexpr int kHalf = kNr / 2;
  const int width = N >= kNr ? kNr : (N >= kHalf && kHalf >= 2 ? kHalf : 0);
  if (width > 0 && !ta && N % width != 0) {
    // The ragged last columns as narrower tiles read in place, rather than a packed,
    // zero-padded panel through the tile buffer (e.g. dW of a 28-input layer). Not for
    // op(A) = A^T, which each call would pack again.
    const Idx main = N / width * width;
    gemm_impl<S>(M, main, K, A, lda, ta, B, ldb, tb, C, ldc, accumulate, scratch);
    gemm_impl<S>(M, N - main, K, A, lda, ta, tb ? B + main : B + main * ldb, ldb, tb, C + main * ldc,
                 ldc, accumulate, scratch);
    return;
  }
  if (N >= kNr)
    gemm_tiles<S, kNr>(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, accumulate, scratch);
  else if (N >= kHalf && kHalf >= 2)
    gemm_tiles<S, kHalf>(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, accumulate, scratch);
  else if (N == 3 && kHalf > 3)
    gemm_tiles<S, 3>(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, accumulate, scratch);
  else if (N == 2 && kHalf > 2)
    gemm_tiles<S, 2>(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, accumulate, scratch);
  else
    gemm_tiles<S, 1>(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, accumulate, scratch);
}

// W-lane vectors (W a power of two up to kLanes), for the row blocks narrower than a vector.
template <typename S, int W>
struct VecN {
  typedef S type __attribute__((vector_size(W * sizeof(S)), aligned(sizeof(S)), may_alias));
};

// gb[i0 .. i0 + NB·W) += Σ_j d[i + j·ld] in increasing j, held in NB registers of W lanes.
template <typename S, int W, int NB>
void row_sums_block(Idx n, const S* d, Idx ld, S* gb) {
  using V = typename VecN<S, W>::type;
  V acc[NB];
  for (int v = 0; v < NB; ++v) acc[v] = *reinterpret_cast<const V*>(gb + v * W);
  for (Idx j = 0; j < n; ++j)
    for (int v = 0; v < NB; ++v) acc[v] += *reinterpret_cast<const V*>(d + j * ld + v * W);
  for (int v = 0; v < NB; ++v) *reinterpret_cast<V*>(gb + v * W) = acc[v];
}

// The last r < 2·W rows: one block of W lanes if r >= W, then the rest at W / 2, ..., 1.
template <typename S, int W>
void row_sums_rest(Idx r, Idx n, const S* d, Idx ld, S* gb) {
  if constexpr (W >= 2) {
    if (r >= W) {
      row_sums_block<S, W, 1>(n, d, ld, gb);
      d += W;
      gb += W;
      r -= W;
    }
    row_sums_rest<S, W / 2>(r, n, d, ld, gb);
  } else if (r == 1) {
    S a = gb[0];
    for (Idx j = 0; j < n; ++j) a += d[j * ld];
    gb[0] = a;
  }
}

// gb[i] += Σ_j d[i + j·rows], j = 0, 1, ..., n − 1 in that order (the bias gradient Σ_j δ_j
// in the order of Mlp's former column loop, without its store-to-load chain through gb).
template <typename S>
void row_sums(Idx rows, Idx n, const S* d, S* gb) {
  constexpr int L = kLanes<S>;
  Idx i = 0;
  for (; i + 4 * L <= rows; i += 4 * L) row_sums_block<S, L, 4>(n, d + i, rows, gb + i);
  for (; i + L <= rows; i += L) row_sums_block<S, L, 1>(n, d + i, rows, gb + i);
  row_sums_rest<S, L / 2>(rows - i, n, d + i, rows, gb + i);
}

}  // namespace

std::size_t gemm_scratch_f() { return scratch_size<float>(); }
std::size_t gemm_scratch_d() { return scratch_size<double>(); }
void gemm_f(Idx M, Idx N, Idx K, const float* A, Idx lda, bool ta, const float* B, Idx ldb, bool tb,
            float* C, Idx ldc, bool acc, float* scratch) {
  gemm_impl<float>(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, acc, scratch);
}
void gemm_d(Idx M, Idx N, Idx K, const double* A, Idx lda, bool ta, const double* B, Idx ldb, bool tb,
            double* C, Idx ldc, bool acc, double* scratch) {
  gemm_impl<double>(M, N, K, A, lda, ta, B, ldb, tb, C, ldc, acc, scratch);
}
void row_sums_f(Idx rows, Idx n, const float* d, float* gb) { row_sums<float>(rows, n, d, gb); }
void row_sums_d(Idx rows, Idx n, const double* d, double* gb) { row_sums<double>(rows, n, d, gb); }

}  // namespace selfmodel::nn_detail::SELFMODEL_KERNEL_ISA
