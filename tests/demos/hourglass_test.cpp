// Demo 3, the hourglass (docs/demos/hourglass.md): a silo 36 grain diameters wide, filled 45 deep (settled
// once by hourglass_fill.json, cached, and reused by every run), drains through outlets of D = 6, 8, 10 and 14
// grain diameters d. Each run's discharge rate W is the slope of mass passed against time from 0.15 s to
// 0.6 s. Beverloo's 2D law W = C rho_b sqrt(g) (D - k d)^n, n = 3/2, with C about 1.2 and k about 2.2 for 2D
// disks (Staron, Lagree & Popinet 2014). The test fits n, C and k together (k on a grid, n and C by log-log
// least squares at each k) and, with n = 3/2 fixed, C and k (W^(2/3) is then linear in D).
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "demo_fixture.h"

namespace debrisbox::testing {
namespace {

// The outlet is centred at x = 0.18 m: its edges are the left floor's last point and the right floor's first.
std::string outlet_args(double d_over) {
  char buf[300];
  std::snprintf(buf, sizeof buf, "--set /geometry/walls/0/points/2/0=%.4f --set /geometry/walls/1/points/0/0=%.4f",
                0.18 - 0.005 * d_over, 0.18 + 0.005 * d_over);
  return buf;
}

TEST(DemoHourglass, DischargeRateFollowsBeverloo) {
  const ScratchDir dir("demo-hourglass");
  const std::vector<double> outlets = {6, 8, 10, 14};
  std::vector<double> D, W;
  double d = 0, rho_b = 0, g = 9.81;
  for (double o : outlets) {
    const DemoRun run = run_demo(dir, "hourglass", outlet_args(o) + " --cache '" + (dir / "cache").string() + "'",
                                 "D" + std::to_string(static_cast<int>(o)));
    ASSERT_EQ(run.status, 0) << run.err;
    const nlohmann::json& m = run.measured();
    ASSERT_TRUE(m.at("value").is_number()) << m.dump();
    D.push_back(m.at("outlet_width_m").get<double>());
    W.push_back(m.at("value").get<double>());
    d = m.at("grain_diameter_m").get<double>();
    rho_b = m.at("bulk_density_kg_per_m3").get<double>();
    std::printf("D = %.2f d: W = %.2f kg/(m s) (Beverloo C = 1.2, k = 2.2: %.2f)\n", D.back() / d, W.back(),
                m.at("expected_value").get<double>());
  }
  const double scale = rho_b * std::sqrt(g);
  // n, C and k together: for each k, ln W = ln(C scale) + n ln(D - k d) by least squares; keep the best k.
  double best = INFINITY, k3 = 0, n3 = 0, C3 = 0;
  for (double k = 0.0; k < 0.95 * D.front() / d; k += 0.01) {
    double N = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < D.size(); ++i) {
      const double x = std::log(D[i] - k * d), y = std::log(W[i]);
      N += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
    }
    const double n = (N * sxy - sx * sy) / (N * sxx - sx * sx), b = (sy - n * sx) / N;
    double ss = 0;
    for (std::size_t i = 0; i < D.size(); ++i) ss += std::pow(std::log(W[i]) - b - n * std::log(D[i] - k * d), 2);
    if (ss < best) best = ss, k3 = k, n3 = n, C3 = std::exp(b) / scale;
  }
  // n = 3/2 fixed: W^(2/3) = (C scale)^(2/3) (D - k d).
  double N = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < D.size(); ++i) {
    const double y = std::pow(W[i], 2.0 / 3.0);
    N += 1, sx += D[i], sy += y, sxx += D[i] * D[i], sxy += D[i] * y;
  }
  const double slope = (N * sxy - sx * sy) / (N * sxx - sx * sx), icpt = (sy - slope * sx) / N;
  const double C2 = std::pow(slope, 1.5) / scale, k2 = -icpt / slope / d;
  std::printf("fit n, C, k: n = %.3f, C = %.3f, k = %.2f; fit with n = 3/2: C = %.3f, k = %.2f (rho_b = %.0f kg/m3)\n",
              n3, C3, k3, C2, k2, rho_b);
  RecordProperty("exponent", std::to_string(n3));
  RecordProperty("C", std::to_string(C2));
  RecordProperty("k", std::to_string(k2));
  // The exponent, 3/2 +- 0.1: four outlets with k free leave n and k correlated; 0.1 is about what a 10 %
  // scatter of W between runs moves n by over this range of D.
  EXPECT_NEAR(n3, 1.5, 0.1);
  // With n = 3/2, C within 25 % of 1.2 and k within [0, 4] (published 2D disks: 1.2 and 2.2; k is the least
  // constrained, set by the smallest outlets).
  EXPECT_NEAR(C2, 1.2, 0.3);
  EXPECT_GE(k2, 0.0);
  EXPECT_LE(k2, 4.0);
}

}  // namespace
}  // namespace debrisbox::testing
