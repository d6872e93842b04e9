#pragma once
// The vector width, in bytes, of the instruction set a kernels_<isa>.cpp file is compiled for
// (included by gemm_kernels.hpp and activation_kernels.hpp).
#if defined(__AVX512F__)
#define SELFMODEL_KERNEL_VEC_BYTES 64
#elif defined(__AVX__)
#define SELFMODEL_KERNEL_VEC_BYTES 32
#else
#define SELFMODEL_KERNEL_VEC_BYTES 16
#endif
