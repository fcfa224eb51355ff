#include "core/analysis/motion_check.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace starbench {

MotionError fitMotionError(const Eigen::MatrixXd &commanded_px, const Eigen::MatrixXd &offset_px)
{
    const Eigen::Index n = commanded_px.rows();
    const Eigen::Index k = commanded_px.cols();
    if (offset_px.rows() != n || offset_px.cols() != 2 || n < k + 1)
        throw std::invalid_argument("motion check: needs more points than commanded coordinates and two offsets");
    // Centred coordinates: the intercept separates from the slopes exactly.
    const Eigen::MatrixXd centred = commanded_px.rowwise() - commanded_px.colwise().mean();
    const Eigen::MatrixXd normal = centred.transpose() * centred;
    const Eigen::LDLT<Eigen::MatrixXd> solver(normal);
    if (solver.info() != Eigen::Success || !(normal.determinant() > 0.0))
        throw std::invalid_argument("motion check: the commanded positions do not span their coordinates");
    const Eigen::MatrixXd centred_offset = offset_px.rowwise() - offset_px.colwise().mean();
    MotionError out;
    out.slope_px_per_px = solver.solve(centred.transpose() * centred_offset);
    out.residual_px = centred_offset - centred * out.slope_px_per_px;
    const Eigen::MatrixXd &residual = out.residual_px;
    const Eigen::MatrixXd inverse = solver.solve(Eigen::MatrixXd::Identity(k, k));
    const Eigen::Index dof = n - k - 1;
    out.standard_error_px_per_px = Eigen::MatrixXd::Zero(k, 2);
    for (Eigen::Index j = 0; j < 2 && dof > 0; ++j) {
        const double variance = residual.col(j).squaredNorm() / static_cast<double>(dof);
        for (Eigen::Index i = 0; i < k; ++i)
            out.standard_error_px_per_px(i, j) = std::sqrt(variance * inverse(i, i));
    }
    return out;
}

std::string motionErrorBeyond(const MotionError &error, double tolerance_px_per_px, const char *const *commanded_names)
{
    static const char *const offset_names[] = {"x", "y"};
    double worst = 0.0;
    std::string what;
    for (Eigen::Index i = 0; i < error.slope_px_per_px.rows(); ++i)
        for (Eigen::Index j = 0; j < 2; ++j) {
            const double slope = error.slope_px_per_px(i, j);
            const double excess =
                std::fabs(slope) - tolerance_px_per_px - 3.0 * error.standard_error_px_per_px(i, j);
            if (excess > worst || !std::isfinite(slope)) {
                worst = std::isfinite(slope) ? excess : HUGE_VAL;
                char text[160];
                std::snprintf(text, sizeof text, "the offset along %s changes by %.4g px per px of commanded %s",
                              offset_names[j], slope, commanded_names[i]);
                what = text;
            }
        }
    return what;
}

} // namespace starbench
