#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <span>
#include <vector>

namespace starbench {

// One least-squares fit of values over the design's positions.
struct SurfaceFit {
    std::vector<double> coefficients;  // in the design's term order, scaled variables
    std::vector<double> fitted;        // f(u_i, v_i)
    std::vector<double> residuals;     // value_i - f(u_i, v_i)
};

// Least-squares polynomial surface z = f(u, v) of total degree `order`: the terms
// u'^i v'^j with i + j <= order (10 for a cubic), where u' and v' are u and v centred
// on the middle of their range and divided by the half range, so the monomials stay
// within [-1, 1] and the design matrix is well conditioned whatever the units of u, v.
//
// The design (positions and order) is factorised once (Householder QR), so several
// value sets over the same positions (the LSFE total angle and its X and Y components)
// cost one back-substitution each.
class PolynomialSurfaceDesign {
public:
    // Throws std::invalid_argument when the order is outside [0, 6], u and v differ in
    // length or hold a non-finite value, there are fewer positions than coefficients,
    // or the positions cannot determine the surface (all on a line, or on a curve of
    // low degree): the condition number of the scaled design matrix exceeds
    // `max_condition_number`.
    PolynomialSurfaceDesign(std::span<const double> u, std::span<const double> v, int order,
                            double max_condition_number = 1e10);

    int order() const { return order_; }
    int coefficientCount() const { return static_cast<int>(design_.cols()); }
    int positionCount() const { return static_cast<int>(design_.rows()); }
    // Ratio of the largest to the smallest singular value of the scaled design matrix.
    double conditionNumber() const { return condition_number_; }
    // The exponents (i, j) of u'^i v'^j, one per coefficient.
    const std::vector<Eigen::Vector2i> &termExponents() const { return exponents_; }

    // Throws std::invalid_argument when the values do not match the positions in
    // number or hold a non-finite value.
    SurfaceFit fit(std::span<const double> values) const;
    // The fitted surface at (u, v), in the units of the values.
    double evaluate(const SurfaceFit &fit, double u, double v) const;

private:
    Eigen::RowVectorXd termsAt(double u, double v) const;

    int order_;
    double u_centre_ = 0.0, u_half_range_ = 1.0;
    double v_centre_ = 0.0, v_half_range_ = 1.0;
    std::vector<Eigen::Vector2i> exponents_;
    Eigen::MatrixXd design_;
    Eigen::HouseholderQR<Eigen::MatrixXd> qr_;
    double condition_number_ = 0.0;
};

} // namespace starbench
