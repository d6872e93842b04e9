#pragma once
// Private. Include first, before any Eigen header, in translation units that vectorise Eigen
// double code: GCC 12's AVX-512 intrinsics (_mm512_undefined_pd and friends, used by Eigen's
// packet math) trigger a false -Wmaybe-uninitialized once inlined (GCC PR 105593, fixed in
// GCC 13). The pragma only needs to be active where the intrinsic headers are first read.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
