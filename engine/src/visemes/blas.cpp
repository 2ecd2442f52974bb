#include "blas.h"

#include <cblas.h>

#include <mutex>

namespace dv::visemes::detail {

namespace {

void singleThreaded()
{
    static std::once_flag once;
    std::call_once(once, [] { openblas_set_num_threads(1); });
}

} // namespace

void gemmABt(int m, int n, int k, float alpha, const float *a, int lda, const float *b, int ldb, float *c, int ldc)
{
    if (m == 0 || n == 0)
        return;
    singleThreaded();
    // Column-major view: a is k x m (lda), b is k x n (ldb); c = alpha a^T b.
    cblas_sgemm(CblasColMajor, CblasTrans, CblasNoTrans, m, n, k, alpha, a, lda, b, ldb, 0.0f, c, ldc);
}

void gemmABt(int m, int n, int k, double alpha, const double *a, int lda, const double *b, int ldb, double *c, int ldc)
{
    if (m == 0 || n == 0)
        return;
    singleThreaded();
    cblas_dgemm(CblasColMajor, CblasTrans, CblasNoTrans, m, n, k, alpha, a, lda, b, ldb, 0.0, c, ldc);
}

} // namespace dv::visemes::detail
