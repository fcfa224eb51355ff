#include "core/analysis/surface_fit.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace starbench {
namespace {

void requireFinite(std::span<const double> values, const char *what)
{
    for (std::size_t i = 0; i < values.size(); ++i)
        if (!std::isfinite(values[i]))
            throw std::invalid_argument(std::string("surface fit: ") + what + " of position "
                                        + std::to_string(i) + " is not finite");
}

// Centre and half range of a coordinate; a zero range means every position shares the
// coordinate, which no surface of order >= 1 can be fitted over.
void centreAndHalfRange(std::span<const double> values, const char *what, int order,
                        double &centre, double &half_range)
{
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    centre = 0.5 * (*lo + *hi);
    half_range = 0.5 * (*hi - *lo);
    if (half_range <= 0.0) {
        if (order > 0)
            throw std::invalid_argument(std::string("surface fit: every position has the same ")
                                        + what + "; an order-" + std::to_string(order)
                                        + " surface needs positions spread in both coordinates");
        half_range = 1.0;
    }
}

} // namespace

PolynomialSurfaceDesign::PolynomialSurfaceDesign(std::span<const double> u, std::span<const double> v,
                                                 int order, double max_condition_number)
    : order_(order)
{
    if (order < 0 || order > 6)
        throw std::invalid_argument("surface fit: order must be in [0, 6], got " + std::to_string(order));
    if (u.size() != v.size())
        throw std::invalid_argument("surface fit: " + std::to_string(u.size()) + " u values but "
                                    + std::to_string(v.size()) + " v values");
    for (int total = 0; total <= order; ++total)
        for (int j = 0; j <= total; ++j)
            exponents_.emplace_back(total - j, j);
    const auto terms = static_cast<Eigen::Index>(exponents_.size());
    if (static_cast<Eigen::Index>(u.size()) < terms)
        throw std::invalid_argument("surface fit: " + std::to_string(u.size())
                                    + " positions cannot support an order-" + std::to_string(order)
                                    + " surface, which has " + std::to_string(terms) + " coefficients");
    requireFinite(u, "u");
    requireFinite(v, "v");
    centreAndHalfRange(u, "u", order, u_centre_, u_half_range_);
    centreAndHalfRange(v, "v", order, v_centre_, v_half_range_);

    design_.resize(static_cast<Eigen::Index>(u.size()), terms);
    for (std::size_t i = 0; i < u.size(); ++i)
        design_.row(static_cast<Eigen::Index>(i)) = termsAt(u[i], v[i]);
    qr_.compute(design_);

    // The singular values of R are those of the design matrix (Q is orthogonal).
    const Eigen::MatrixXd r = qr_.matrixQR().topRows(terms).triangularView<Eigen::Upper>();
    const Eigen::VectorXd singular = Eigen::JacobiSVD<Eigen::MatrixXd>(r).singularValues();
    const double smallest = singular(terms - 1);
    condition_number_ = smallest > 0.0 ? singular(0) / smallest : std::numeric_limits<double>::infinity();
    if (!(condition_number_ <= max_condition_number))
        throw std::invalid_argument("surface fit: the " + std::to_string(u.size())
                                    + " positions cannot determine an order-" + std::to_string(order)
                                    + " surface (condition number " + std::to_string(condition_number_)
                                    + " exceeds " + std::to_string(max_condition_number)
                                    + "; are they all on a line?)");
}

Eigen::RowVectorXd PolynomialSurfaceDesign::termsAt(double u, double v) const
{
    const double us = (u - u_centre_) / u_half_range_;
    const double vs = (v - v_centre_) / v_half_range_;
    Eigen::RowVectorXd row(static_cast<Eigen::Index>(exponents_.size()));
    for (std::size_t k = 0; k < exponents_.size(); ++k)
        row(static_cast<Eigen::Index>(k)) = std::pow(us, exponents_[k].x()) * std::pow(vs, exponents_[k].y());
    return row;
}

SurfaceFit PolynomialSurfaceDesign::fit(std::span<const double> values) const
{
    if (static_cast<Eigen::Index>(values.size()) != design_.rows())
        throw std::invalid_argument("surface fit: " + std::to_string(values.size())
                                    + " values for " + std::to_string(design_.rows()) + " positions");
    requireFinite(values, "value");
    const Eigen::Map<const Eigen::VectorXd> z(values.data(), static_cast<Eigen::Index>(values.size()));
    const Eigen::VectorXd coefficients = qr_.solve(z);
    const Eigen::VectorXd fitted = design_ * coefficients;

    SurfaceFit result;
    result.coefficients.assign(coefficients.begin(), coefficients.end());
    result.fitted.assign(fitted.begin(), fitted.end());
    result.residuals.resize(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
        result.residuals[i] = values[i] - result.fitted[i];
    return result;
}

double PolynomialSurfaceDesign::evaluate(const SurfaceFit &fit, double u, double v) const
{
    if (static_cast<Eigen::Index>(fit.coefficients.size()) != design_.cols())
        throw std::invalid_argument("surface fit: " + std::to_string(fit.coefficients.size())
                                    + " coefficients for a design with " + std::to_string(design_.cols()));
    const Eigen::Map<const Eigen::VectorXd> c(fit.coefficients.data(), design_.cols());
    return termsAt(u, v).dot(c);
}

} // namespace starbench
