#pragma once
// The matrix products behind every distance in this module (kNN, Dn, medoids, k-means),
// through OpenBLAS. Debian builds OpenBLAS with DYNAMIC_ARCH: it picks AVX2/FMA or AVX-512
// kernels for the CPU it runs on, whereas Eigen's own products are compiled for baseline
// x86-64 (SSE2) like the rest of the program. Measured here on one core, 1024 x 8192 x
// 180 in float: Eigen 23 GFLOP/s, OpenBLAS 51 GFLOP/s.
//
// OpenBLAS runs single-threaded in the calling thread (set once, process-wide, on first
// use): this module parallelises over blocks itself, and OpenBLAS's own threads on top of
// ours would oversubscribe the cores.

namespace dv::visemes::detail {

// c = alpha * a * b^T: a is m x k and b is n x k, both row-major with row strides lda and
// ldb; c is m x n column-major with column stride ldc (c(i, j) = c[j * ldc + i]).
void gemmABt(int m, int n, int k, float alpha, const float *a, int lda, const float *b, int ldb, float *c, int ldc);
void gemmABt(int m, int n, int k, double alpha, const double *a, int lda, const double *b, int ldb, double *c,
             int ldc);

} // namespace dv::visemes::detail
