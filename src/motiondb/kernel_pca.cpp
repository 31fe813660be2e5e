#include "motiondb/kernel_pca.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "core/error.h"

namespace mocapnav::motiondb {
namespace {

// Eigenvalues below this share of the largest are the numerical rank deficit of centred
// data (N examples span at most N - 1 directions) and make no usable axis.
constexpr double kRelativeEigenFloor = 1e-10;

int UsableCount(const Eigen::VectorXd& descending) {
    int n = 0;
    const double floor = descending.size() ? descending[0] * kRelativeEigenFloor : 0;
    while (n < descending.size() && descending[n] > floor && descending[n] > 0) ++n;
    return n;
}

// Makes each axis's largest-magnitude entry positive, so fits are comparable run to run.
void FixSigns(Eigen::MatrixXd& axes) {
    for (Eigen::Index c = 0; c < axes.cols(); ++c) {
        Eigen::Index i = 0;
        axes.col(c).cwiseAbs().maxCoeff(&i);
        if (axes(i, c) < 0) axes.col(c) *= -1;
    }
}

}  // namespace

Eigen::MatrixXd PcaModel::ProjectRows(const Eigen::MatrixXd& rows) const {
    return (rows.rowwise() - mean.transpose()) * axes;
}

Eigen::VectorXd PcaModel::Reconstruct(const Eigen::VectorXd& y, int k) const {
    const int n = (k < 0 || k > components()) ? components() : k;
    return mean + axes.leftCols(n) * y.head(n);
}

double PcaModel::ExplainedShare(int k) const {
    const double total = eigenvalues.sum();
    return total > 0 ? eigenvalues.head(std::min<Eigen::Index>(k, eigenvalues.size())).sum() / total
                     : 0;
}

PcaModel PcaModel::Truncated(int k) const {
    PcaModel m = *this;
    m.axes = axes.leftCols(std::min(k, components()));
    return m;
}

PcaModel FitKernelPca(const Eigen::MatrixXd& rows, int k) {
    MOCAPNAV_CHECK(rows.rows() >= 2, "PCA needs at least two examples");
    PcaModel m;
    m.mean = rows.colwise().mean().transpose();
    const Eigen::MatrixXd x = rows.rowwise() - m.mean.transpose();   // N x d, centred
    const Eigen::MatrixXd gram = x * x.transpose();                  // N x N (step 4)
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);  // step 5 (ascending)
    const Eigen::VectorXd values = eig.eigenvalues().reverse();
    const int usable = UsableCount(values);
    const int keep = (k <= 0 || k > usable) ? usable : k;
    m.eigenvalues = values.head(usable);
    m.axes.resize(x.cols(), keep);
    for (int c = 0; c < keep; ++c) {
        const Eigen::VectorXd v = eig.eigenvectors().col(eig.eigenvectors().cols() - 1 - c);
        m.axes.col(c) = x.transpose() * v / std::sqrt(values[c]);  // u_k = X^T v_k / sqrt(l_k)
    }
    FixSigns(m.axes);
    return m;
}

PcaModel FitCovariancePca(const Eigen::MatrixXd& rows, int k) {
    MOCAPNAV_CHECK(rows.rows() >= 2, "PCA needs at least two examples");
    PcaModel m;
    m.mean = rows.colwise().mean().transpose();
    const Eigen::MatrixXd x = rows.rowwise() - m.mean.transpose();
    // The covariance X^T X's eigenvectors are the right singular vectors of X, its eigenvalues
    // the squared singular values. The SVD of the N x d data costs O(N^2 d), where the d x d
    // eigendecomposition costs O(d^3): height vectors are far longer than there are examples.
    const Eigen::BDCSVD<Eigen::MatrixXd> svd(x, Eigen::ComputeThinV);
    const Eigen::VectorXd values = svd.singularValues().array().square();  // descending
    const int usable = std::min<int>(UsableCount(values), static_cast<int>(rows.rows()) - 1);
    const int keep = (k <= 0 || k > usable) ? usable : k;
    m.eigenvalues = values.head(usable);
    m.axes = svd.matrixV().leftCols(keep);
    FixSigns(m.axes);
    return m;
}

int ComponentsForShare(const Eigen::VectorXd& eigenvalues, double share) {
    const double total = eigenvalues.sum();
    double sum = 0;
    for (Eigen::Index i = 0; i < eigenvalues.size(); ++i) {
        sum += eigenvalues[i];
        if (sum >= share * total) return static_cast<int>(i) + 1;
    }
    return static_cast<int>(eigenvalues.size());
}

}  // namespace mocapnav::motiondb
