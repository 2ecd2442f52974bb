#pragma once
// Eigen helpers shared by the kNN search, k-means, medoids and Dn: squared Euclidean
// distances between blocks of rows as ||a||^2 + ||b||^2 - 2 a.b, one GEMM per block pair
// (OpenBLAS, blas.h).

#include <dv/visemes/features.h>

#include "blas.h"

#include <Eigen/Dense>

#include <cstddef>

namespace dv::visemes::detail {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstRowMap = Eigen::Map<const RowMatrix>;

inline ConstRowMap asMatrix(FeatureView f)
{
    return ConstRowMap(f.data, static_cast<Eigen::Index>(f.rows), static_cast<Eigen::Index>(f.cols));
}

// out(i, j) = max(0, ||a_i||^2 + ||b_j||^2 - 2 a_i . b_j). `out` is resized.
inline void squaredDistances(const Eigen::Ref<const RowMatrix> &a, const Eigen::Ref<const Eigen::VectorXd> &aNorms,
                             const Eigen::Ref<const RowMatrix> &b, const Eigen::Ref<const Eigen::VectorXd> &bNorms,
                             Eigen::MatrixXd &out)
{
    out.resize(a.rows(), b.rows());
    gemmABt(static_cast<int>(a.rows()), static_cast<int>(b.rows()), static_cast<int>(a.cols()), -2.0, a.data(),
            static_cast<int>(a.outerStride()), b.data(), static_cast<int>(b.outerStride()), out.data(),
            static_cast<int>(out.rows()));
    out.colwise() += aNorms;
    out.rowwise() += bNorms.transpose();
    out = out.cwiseMax(0.0);
}

// Direct sqrt(sum (a-b)^2), free of the cancellation of the GEMM form.
inline double distance(const double *a, const double *b, std::size_t d)
{
    double s = 0;
    for (std::size_t i = 0; i < d; ++i) {
        const double t = a[i] - b[i];
        s += t * t;
    }
    return std::sqrt(s);
}

} // namespace dv::visemes::detail
