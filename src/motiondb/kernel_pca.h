#pragma once
// PCA of height vectors (paper Sec. 5.1, Eq. 3). With N examples of d = 5m values and
// N << d, the linear-kernel route diagonalises the N x N Gram matrix G = X X^T instead of
// the d x d covariance X^T X: G = V L V^T gives the principal axes u_k = X^T v_k / sqrt(l_k).
// Both routes give the same coordinates up to the sign of each axis.

#include <Eigen/Core>

namespace mocapnav::motiondb {

// A fitted PCA: mean, axes and eigenvalues, and the coordinates y = U^T (x - mean).
struct PcaModel {
    Eigen::VectorXd mean;         // d
    Eigen::MatrixXd axes;         // d x k, orthonormal columns, in decreasing variance
    Eigen::VectorXd eigenvalues;  // of X X^T (or X^T X), all non-negligible ones, decreasing
    int components() const { return static_cast<int>(axes.cols()); }
    int dimension() const { return static_cast<int>(mean.size()); }

    // Coordinates of one vector (Eq. 3).
    Eigen::VectorXd Project(const Eigen::VectorXd& x) const {
        return axes.transpose() * (x - mean);
    }
    // Coordinates of the rows of X (N x d) as an N x k matrix.
    Eigen::MatrixXd ProjectRows(const Eigen::MatrixXd& rows) const;
    // mean + U_k y with the first `k` components of y (all when k < 0).
    Eigen::VectorXd Reconstruct(const Eigen::VectorXd& y, int k = -1) const;
    // Share of the total variance held by the first k components.
    double ExplainedShare(int k) const;
    // Keeps only the first k axes.
    PcaModel Truncated(int k) const;
};

// Fits through the N x N Gram matrix, keeping `k` components (all usable ones when k <= 0 or
// k exceeds them). Rows of `rows` are the examples.
PcaModel FitKernelPca(const Eigen::MatrixXd& rows, int k);
// The same fit as plain PCA: the covariance matrix's eigenvectors, found as the right singular
// vectors of the centred data (an SVD, O(N^2 d), rather than the d x d eigendecomposition,
// O(d^3)). Kept to check the kernel route by another one.
PcaModel FitCovariancePca(const Eigen::MatrixXd& rows, int k);
// The smallest k whose components hold at least `share` of the variance.
int ComponentsForShare(const Eigen::VectorXd& eigenvalues, double share);

}  // namespace mocapnav::motiondb
