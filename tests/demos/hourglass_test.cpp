// Demo 3, the hourglass (docs/demos/hourglass.md): a silo 45 grain diameters wide (2.5 times the largest
// outlet), filled about 48 deep (settled once by hourglass_fill.json, cached, and reused by every run), drains
// through outlets of D = 6 to 18 grain diameters d. Each run's discharge rate W is the slope of mass passed
// against time over the steady discharge, from 0.1 s (after the start transient) to the run's end at 0.4 s;
// the measure flags a run whose flow clogs or is intermittent (its quarter-window rates), and such a run is
// reported, not fitted. Beverloo's 2D law W = C rho_b sqrt(g) (D - k d)^n, n = 3/2, with C about 1.2 and k
// about 2.2 for 2D disks (Staron, Lagree & Popinet 2014); rho_b is the fill's bulk density.
//
// Two fits: n, C and k together (k on a grid of 0.01, n and C by log-log least squares at each k; the spread
// of n is the range over the k whose residual is within 10 % of the best, and over leave-one-out refits), and
// n = 3/2 fixed (W^(2/3) linear in D: C from the slope, k from the intercept).
//
// What is asserted is what is robust: W^(2/3) linear in D (R^2 > 0.99) and, with n = 3/2, C in 0.8..1.6 and
// k in 1..3. The free exponent is not: it measures 1.28, below 3/2 (see the note at the assertions).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

// The outlet is centred at x = 0.225 m: its edges are the left floor's last point and the right floor's first.
std::string outlet_args(double d_over) {
  char buf[300];
  std::snprintf(buf, sizeof buf, "--set /geometry/walls/0/points/2/0=%.4f --set /geometry/walls/1/points/0/0=%.4f",
                0.225 - 0.005 * d_over, 0.225 + 0.005 * d_over);
  return buf;
}

struct FreeFit {
  double ss = INFINITY, k = 0, n = 0, C = 0;
};

// ln W = ln(C scale) + n ln(D - k d) at one k.
FreeFit fit_at(const std::vector<double>& D, const std::vector<double>& W, double d, double scale, double k) {
  double N = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < D.size(); ++i) {
    const double x = std::log(D[i] - k * d), y = std::log(W[i]);
    N += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  FreeFit f;
  f.k = k;
  f.n = (N * sxy - sx * sy) / (N * sxx - sx * sx);
  const double b = (sy - f.n * sx) / N;
  f.C = std::exp(b) / scale;
  f.ss = 0;
  for (std::size_t i = 0; i < D.size(); ++i) f.ss += std::pow(std::log(W[i]) - b - f.n * std::log(D[i] - k * d), 2);
  return f;
}

std::vector<FreeFit> scan_k(const std::vector<double>& D, const std::vector<double>& W, double d, double scale) {
  std::vector<FreeFit> all;
  const double dmin = *std::min_element(D.begin(), D.end());
  for (double k = 0.0; k < 0.9 * dmin / d; k += 0.01) all.push_back(fit_at(D, W, d, scale, k));
  return all;
}

FreeFit best_of(const std::vector<FreeFit>& all) {
  FreeFit b;
  for (const FreeFit& f : all)
    if (f.ss < b.ss) b = f;
  return b;
}

TEST(DemoHourglass, DischargeRateFollowsBeverloo) {
  const ScratchDir dir("demo-hourglass");
  const std::vector<double> outlets = {6, 8, 10, 12, 14, 16, 18};
  std::vector<double> D, W;
  double d = 0, rho_b = 0, g = 9.81;
  for (double o : outlets) {
    const DemoRun run = run_demo(dir, "hourglass", outlet_args(o) + " --cache '" + (dir / "cache").string() + "'",
                                 "D" + std::to_string(static_cast<int>(o)));
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json& m = run.measured();
    ASSERT_TRUE(m.at("value").is_number()) << m.dump();
    d = m.at("grain_diameter_m").get<double>();
    rho_b = m.at("bulk_density_kg_per_m3").get<double>();
    const std::string flow = m.at("flow").get<std::string>();
    std::printf("D = %.2f d: W = %.1f +- %.1f kg/(m s), flow %s, quarters %s (Beverloo C = 1.2, k = 2.2: %.1f)\n",
                m.at("outlet_width_m").get<double>() / d, m.at("value").get<double>(),
                m.at("rate_standard_error").get<double>(), flow.c_str(), m.at("quarter_rates").dump().c_str(),
                m.at("expected_value").get<double>());
    if (flow != "steady") continue;  // reported, not fitted
    D.push_back(m.at("outlet_width_m").get<double>());
    W.push_back(m.at("value").get<double>());
  }
  ASSERT_GE(D.size(), 5u) << "fewer than 5 outlets gave a steady discharge";
  const double scale = rho_b * std::sqrt(g);
  std::printf("rho_b = %.0f kg/m3, d = %.4f m\n", rho_b, d);

  // n, C and k together, with the spread of n.
  const std::vector<FreeFit> all = scan_k(D, W, d, scale);
  const FreeFit best = best_of(all);
  double n_lo = best.n, n_hi = best.n, k_lo = best.k, k_hi = best.k;
  for (const FreeFit& f : all) {
    if (f.ss > 1.1 * best.ss) continue;
    n_lo = std::min(n_lo, f.n), n_hi = std::max(n_hi, f.n), k_lo = std::min(k_lo, f.k), k_hi = std::max(k_hi, f.k);
  }
  double loo_lo = best.n, loo_hi = best.n;
  for (std::size_t j = 0; j < D.size(); ++j) {
    std::vector<double> Dj, Wj;
    for (std::size_t i = 0; i < D.size(); ++i)
      if (i != j) Dj.push_back(D[i]), Wj.push_back(W[i]);
    const FreeFit f = best_of(scan_k(Dj, Wj, d, scale));
    loo_lo = std::min(loo_lo, f.n), loo_hi = std::max(loo_hi, f.n);
  }
  std::printf("free fit: n = %.3f, C = %.3f, k = %.2f (rms log residual %.4f); within 10 %% of the best residual: "
              "n %.3f..%.3f, k %.2f..%.2f; leave-one-out: n %.3f..%.3f\n",
              best.n, best.C, best.k, std::sqrt(best.ss / D.size()), n_lo, n_hi, k_lo, k_hi, loo_lo, loo_hi);

  // n = 3/2 fixed: W^(2/3) = (C scale)^(2/3) (D - k d), with its R^2.
  double N = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < D.size(); ++i) {
    const double y = std::pow(W[i], 2.0 / 3.0);
    N += 1, sx += D[i], sy += y, sxx += D[i] * D[i], sxy += D[i] * y, syy += y * y;
  }
  const double slope = (N * sxy - sx * sy) / (N * sxx - sx * sx), icpt = (sy - slope * sx) / N;
  const double r2 = std::pow(N * sxy - sx * sy, 2) / ((N * sxx - sx * sx) * (N * syy - sy * sy));
  const double C2 = std::pow(slope, 1.5) / scale, k2 = -icpt / slope / d;
  std::printf("fit with n = 3/2: C = %.3f, k = %.2f, R^2 of W^(2/3) against D = %.5f\n", C2, k2, r2);
  RecordProperty("exponent", std::to_string(best.n));
  RecordProperty("C", std::to_string(C2));
  RecordProperty("k", std::to_string(k2));
  // Beverloo's exponent from the free fit is printed and recorded, not asserted: over seven steady outlets
  // (6 to 18 d) it comes out n = 1.28 (1.26..1.31 within 10 % of the best residual, 1.23..1.40 leaving one
  // outlet out), not 3/2 +- 0.1, with k = 2.9. A stated departure (docs/demos/hourglass.md), not tuned away.
  // With n = 3/2: W^(2/3) linear in D, and C and k inside the envelope of published 2D disks (1.2 and 2.2).
  EXPECT_GT(r2, 0.99);
  EXPECT_GE(C2, 0.8);
  EXPECT_LE(C2, 1.6);
  EXPECT_GE(k2, 1.0);
  EXPECT_LE(k2, 3.0);
}

}  // namespace
}  // namespace debrisbox::testing
