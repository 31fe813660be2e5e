#include "motiondb/kernel_pca.h"

#include <gtest/gtest.h>

namespace mocapnav::motiondb {
namespace {

Eigen::MatrixXd RandomRows(int n, int d, unsigned seed) {
    std::srand(seed);
    Eigen::MatrixXd rows = Eigen::MatrixXd::Random(n, d);
    rows.col(0) *= 5;  // distinct variances, so the axes are well defined
    rows.col(1) *= 3;
    return rows;
}

TEST(KernelPca, GramRouteEqualsCovarianceRouteUpToSign) {
    const Eigen::MatrixXd rows = RandomRows(12, 40, 3);
    const PcaModel kernel = FitKernelPca(rows, 5);
    const PcaModel cov = FitCovariancePca(rows, 5);
    ASSERT_EQ(kernel.components(), 5);
    ASSERT_EQ(cov.components(), 5);
    EXPECT_TRUE(kernel.eigenvalues.head(5).isApprox(cov.eigenvalues.head(5), 1e-9));
    const Eigen::MatrixXd yk = kernel.ProjectRows(rows), yc = cov.ProjectRows(rows);
    for (int c = 0; c < 5; ++c) {
        const double sign = yk.col(c).dot(yc.col(c)) >= 0 ? 1.0 : -1.0;
        EXPECT_TRUE(yk.col(c).isApprox(sign * yc.col(c), 1e-8)) << "component " << c;
    }
}

// At the database's size (95 examples of 3,000 heights) the covariance route gives the same
// components as the kernel route; its axes are orthonormal and span N - 1 directions.
TEST(KernelPca, CovarianceRouteAtTheDatabasesSizeMatchesTheKernelRoute) {
    const Eigen::MatrixXd rows = RandomRows(95, 3000, 11);
    const PcaModel kernel = FitKernelPca(rows, 0), cov = FitCovariancePca(rows, 0);
    ASSERT_EQ(cov.components(), 94);
    ASSERT_EQ(kernel.components(), 94);
    EXPECT_TRUE(kernel.eigenvalues.isApprox(cov.eigenvalues, 1e-9));
    EXPECT_TRUE(
        (cov.axes.transpose() * cov.axes).isApprox(Eigen::MatrixXd::Identity(94, 94), 1e-9));
    const Eigen::MatrixXd yk = kernel.ProjectRows(rows), yc = cov.ProjectRows(rows);
    for (int c = 0; c < 10; ++c) {
        const double sign = yk.col(c).dot(yc.col(c)) >= 0 ? 1.0 : -1.0;
        EXPECT_TRUE(yk.col(c).isApprox(sign * yc.col(c), 1e-7)) << "component " << c;
    }
}

TEST(KernelPca, AxesAreOrthonormalAndRankIsNMinusOne) {
    const Eigen::MatrixXd rows = RandomRows(8, 30, 5);
    const PcaModel m = FitKernelPca(rows, 0);
    EXPECT_EQ(m.components(), 7);  // centred data of 8 examples spans 7 directions
    EXPECT_TRUE((m.axes.transpose() * m.axes).isApprox(Eigen::MatrixXd::Identity(7, 7), 1e-10));
}

TEST(KernelPca, ReconstructionWithAllComponentsIsExact) {
    const Eigen::MatrixXd rows = RandomRows(10, 25, 7);
    const PcaModel m = FitKernelPca(rows, 0);
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
        const Eigen::VectorXd x = rows.row(i).transpose();
        EXPECT_TRUE(m.Reconstruct(m.Project(x)).isApprox(x, 1e-10)) << i;
        // With fewer components the error cannot be smaller.
        EXPECT_GE((m.Reconstruct(m.Project(x), 2) - x).norm(),
                  (m.Reconstruct(m.Project(x), 5) - x).norm() - 1e-12);
    }
}

TEST(KernelPca, ComponentsForShare) {
    Eigen::VectorXd ev(4);
    ev << 6, 3, 0.6, 0.4;
    EXPECT_EQ(ComponentsForShare(ev, 0.5), 1);
    EXPECT_EQ(ComponentsForShare(ev, 0.9), 2);
    EXPECT_EQ(ComponentsForShare(ev, 0.95), 3);
    EXPECT_EQ(ComponentsForShare(ev, 1.0), 4);
}

}  // namespace
}  // namespace mocapnav::motiondb
