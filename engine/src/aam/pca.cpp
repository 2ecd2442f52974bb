#include "pca.h"

#include "dv/core/error.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace dv::aam {

double Pca::retained() const
{
    double kept = 0;
    for (double v : variances)
        kept += v;
    return totalVariance > 0 ? kept / totalVariance : 1.0;
}

std::vector<double> Pca::project(const std::vector<double> &x) const
{
    std::vector<double> p(modes.size(), 0.0);
    for (std::size_t m = 0; m < modes.size(); ++m) {
        double s = 0;
        for (std::size_t i = 0; i < x.size(); ++i)
            s += (x[i] - mean[i]) * modes[m][i];
        p[m] = s;
    }
    return p;
}

std::vector<double> Pca::reconstruct(const std::vector<double> &params) const
{
    std::vector<double> x = mean;
    for (std::size_t m = 0; m < std::min(params.size(), modes.size()); ++m)
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] += params[m] * modes[m][i];
    return x;
}

Pca computePca(const std::vector<std::vector<double>> &samples, double fraction, int maxModes)
{
    const Eigen::Index n = Eigen::Index(samples.size());
    if (n < 2)
        throw Error("PCA needs at least two samples, got " + std::to_string(n));
    const Eigen::Index d = Eigen::Index(samples.front().size());
    Eigen::MatrixXd X(d, n);
    for (Eigen::Index j = 0; j < n; ++j) {
        if (Eigen::Index(samples[std::size_t(j)].size()) != d)
            throw Error("PCA samples differ in dimension");
        X.col(j) = Eigen::Map<const Eigen::VectorXd>(samples[std::size_t(j)].data(), d);
    }
    const Eigen::VectorXd mean = X.rowwise().mean();
    X.colwise() -= mean;

    Eigen::VectorXd values;
    Eigen::MatrixXd vectors; // columns: unit eigenvectors in data space
    if (d <= n) {
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(X * X.transpose() / double(n - 1));
        values = es.eigenvalues().reverse();
        vectors = es.eigenvectors().rowwise().reverse();
    } else {
        // Gram matrix: eigenvectors u of XᵀX give data-space modes X u / |X u|.
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(X.transpose() * X / double(n - 1));
        values = es.eigenvalues().reverse();
        const Eigen::MatrixXd u = es.eigenvectors().rowwise().reverse();
        vectors = X * u;
        for (Eigen::Index k = 0; k < vectors.cols(); ++k) {
            const double norm = vectors.col(k).norm();
            if (norm > 0)
                vectors.col(k) /= norm;
        }
    }
    Pca pca;
    pca.mean.assign(mean.data(), mean.data() + d);
    double total = 0;
    for (Eigen::Index k = 0; k < values.size(); ++k)
        total += std::max(0.0, values(k));
    pca.totalVariance = total;
    double kept = 0;
    const Eigen::Index limit = std::min<Eigen::Index>(values.size(), std::min(n - 1, d));
    for (Eigen::Index k = 0; k < limit; ++k) {
        if (maxModes > 0 && int(pca.modes.size()) >= maxModes)
            break;
        if (total > 0 && kept / total >= fraction - 1e-12)
            break;
        if (values(k) <= total * 1e-12)
            break;
        pca.variances.push_back(values(k));
        pca.modes.emplace_back(vectors.col(k).data(), vectors.col(k).data() + d);
        kept += values(k);
    }
    return pca;
}

} // namespace dv::aam
