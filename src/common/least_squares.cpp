#include "common/least_squares.h"

#include <Eigen/Dense>
#include <stdexcept>

namespace debrisbox {

namespace {

// The points that take part, in index order: y, the weight and the basis values at x.
struct UsedPoints {
  std::vector<double> y, w;
  std::vector<std::vector<double>> phi;  // phi[i][j] = basis j at point i
};

void check_inputs(std::span<const BasisFunction> basis, std::span<const double> x, std::span<const double> y,
                  std::span<const double> weights) {
  if (basis.empty()) throw std::invalid_argument("fit_least_squares: no basis function");
  if (x.size() != y.size()) throw std::invalid_argument("fit_least_squares: x and y differ in length");
  if (!weights.empty() && weights.size() != x.size()) {
    throw std::invalid_argument("fit_least_squares: weights and x differ in length");
  }
  for (double w : weights) {
    if (w < 0.0) throw std::invalid_argument("fit_least_squares: a weight is negative");
  }
}

UsedPoints used_points(std::span<const BasisFunction> basis, std::span<const double> x, std::span<const double> y,
                       std::span<const double> weights) {
  UsedPoints used;
  std::vector<double> phi(basis.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(w) || !(w > 0.0)) continue;
    bool finite = true;
    for (std::size_t j = 0; j < basis.size(); ++j) {
      phi[j] = basis[j](x[i]);
      finite = finite && std::isfinite(phi[j]);
    }
    if (!finite) continue;
    used.y.push_back(y[i]);
    used.w.push_back(w);
    used.phi.push_back(phi);
  }
  return used;
}

// The weight sum, S and R^2 of fit.coefficients over the used points.
void add_goodness(const UsedPoints& used, LeastSquaresFit& fit) {
  double sum_wy = 0.0;
  for (std::size_t i = 0; i < used.y.size(); ++i) {
    fit.weight_sum += used.w[i];
    sum_wy += used.w[i] * used.y[i];
  }
  const double mean_y = sum_wy / fit.weight_sum;
  double residual = 0.0, total = 0.0;
  for (std::size_t i = 0; i < used.y.size(); ++i) {
    double model = 0.0;
    for (std::size_t j = 0; j < fit.coefficients.size(); ++j) model += fit.coefficients[j] * used.phi[i][j];
    residual += used.w[i] * (used.y[i] - model) * (used.y[i] - model);
    total += used.w[i] * (used.y[i] - mean_y) * (used.y[i] - mean_y);
  }
  fit.residual_sum_of_squares = residual;
  fit.r_squared = total > 0.0 ? 1.0 - residual / total : NAN;
}

}  // namespace

LeastSquaresFit fit_least_squares(std::span<const BasisFunction> basis, std::span<const double> x,
                                  std::span<const double> y, std::span<const double> weights) {
  check_inputs(basis, x, y, weights);
  const UsedPoints used = used_points(basis, x, y, weights);
  LeastSquaresFit fit;
  fit.points = used.y.size();
  fit.coefficients.assign(basis.size(), NAN);
  if (fit.points == 0) return fit;

  // Row i scaled by sqrt(w_i): the unweighted problem on these rows is the weighted one.
  const auto n = static_cast<Eigen::Index>(fit.points), m = static_cast<Eigen::Index>(basis.size());
  Eigen::MatrixXd design(n, m);
  Eigen::VectorXd rhs(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double root_w = std::sqrt(used.w[k]);
    for (Eigen::Index j = 0; j < m; ++j) design(i, j) = root_w * used.phi[k][static_cast<std::size_t>(j)];
    rhs(i) = root_w * used.y[k];
  }
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(design);
  const Eigen::VectorXd c = decomposition.solve(rhs);
  fit.rank = static_cast<std::size_t>(decomposition.rank());
  for (Eigen::Index j = 0; j < m; ++j) fit.coefficients[static_cast<std::size_t>(j)] = c(j);
  add_goodness(used, fit);
  return fit;
}

double evaluate(const LeastSquaresFit& fit, std::span<const BasisFunction> basis, double x) {
  double value = 0.0;
  for (std::size_t j = 0; j < basis.size() && j < fit.coefficients.size(); ++j) {
    value += fit.coefficients[j] * basis[j](x);
  }
  return value;
}

}  // namespace debrisbox
