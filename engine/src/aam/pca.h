#pragma once
// Internal to the aam module.
// Principal component analysis keeping a fraction of the variance (§4.1: "the
// dimensionality of each of the respective models is selected such that a given
// proportion (we used 95%) of the total variation is captured").

#include <vector>

namespace dv::aam {

struct Pca
{
    std::vector<double> mean;
    std::vector<std::vector<double>> modes; // orthonormal, strongest first
    std::vector<double> variances;          // of each kept mode (sample variance, n - 1)
    double totalVariance = 0;               // of the data, all modes

    int modeCount() const { return int(modes.size()); }
    int dimension() const { return int(mean.size()); }
    // Fraction of the total variance the kept modes explain.
    double retained() const;
    // Coordinates of x in the kept modes.
    std::vector<double> project(const std::vector<double> &x) const;
    // mean + Σ params_i modes_i (params may be shorter than modeCount()).
    std::vector<double> reconstruct(const std::vector<double> &params) const;
};

// PCA of `samples` (each of the same dimension), keeping the fewest modes whose variance
// reaches `fraction` of the total, and at most `maxModes` (0: no limit). With fewer
// samples than dimensions it works on the samples' Gram matrix, so images of thousands of
// pixels are cheap. Throws dv::Error for fewer than two samples.
Pca computePca(const std::vector<std::vector<double>> &samples, double fraction, int maxModes = 0);

} // namespace dv::aam
