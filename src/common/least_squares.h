// Weighted linear least squares, the one fitting engine of debrisbox: the straight lines (common/line_fit.h:
// the head's radius against rank, convergence orders, the slopes of the analytic cases) and Takahashi's
// velocity profile (analysis/velocity_profile.h) are all cases of it.
//
// The model is y ≈ sum_j c_j phi_j(x) over a few basis functions phi_j; the coefficients minimise
//
//     S(c) = sum_i w_i (y_i - sum_j c_j phi_j(x_i))^2.
//
// It is solved by a complete orthogonal decomposition (Eigen's, in least_squares.cpp: the only file that
// includes Eigen) of the design matrix with rows sqrt(w_i) phi_j(x_i), never by the normal equations, which
// square its condition number. A rank-deficient design (a basis function that is zero at every point, or
// two that are proportional) gives the least-squares solution of minimum norm rather than an error: the
// part of the model the data cannot see gets a zero coefficient.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace debrisbox {

// One basis function of the fit's variable x.
using BasisFunction = std::function<double(double)>;

struct LeastSquaresFit {
  std::vector<double> coefficients;  // c_j, one per basis function; all NaN without a point
  // Weighted coefficient of determination 1 - S / sum_i w_i (y_i - ybar_w)^2, ybar_w the weighted mean of y:
  // 1 for data on the model, 0 for a model no better than the mean, negative for one worse than it (a model
  // without a constant term can be). NaN without a point, or when y does not vary (nothing to explain).
  double r_squared = NAN;
  double residual_sum_of_squares = NAN;  // S at the solution, weighted; NaN without a point
  double weight_sum = 0.0;               // sum of w_i over the points used
  std::size_t points = 0;                // points used (see fit_least_squares)
  std::size_t rank = 0;                  // numerical rank of the weighted design matrix
};

// Fits y[i] at x[i] with weights[i] (all 1 when `weights` is empty). A point is used when x, y, its weight
// and every basis value at it are finite and its weight is > 0; the others are left out (a zero weight
// says "not this one", a non-finite value is a missing measurement). std::invalid_argument when `basis` is
// empty, x and y (or a non-empty `weights`) differ in length, or a weight is negative.
LeastSquaresFit fit_least_squares(std::span<const BasisFunction> basis, std::span<const double> x,
                                  std::span<const double> y, std::span<const double> weights = {});

// The fitted model sum_j c_j phi_j(x) at x.
double evaluate(const LeastSquaresFit& fit, std::span<const BasisFunction> basis, double x);

}  // namespace debrisbox
