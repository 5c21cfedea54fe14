// What the plot tests share (tests/unit/plots/): synthetic run folders written in the format debrisbox
// writes (headers copied from real outputs), checks of the PNGs and the scripts beside them, and a fresh
// folder per test. Tests that draw skip when gnuplot is not on PATH (REQUIRE_GNUPLOT); the ones about
// inputs and errors that stop before drawing run everywhere.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "plots/gnuplot.h"

#define REQUIRE_GNUPLOT() \
  if (!::debrisbox::plot_test::have_gnuplot()) GTEST_SKIP() << "gnuplot is not on PATH"

namespace debrisbox::plot_test {

namespace fs = std::filesystem;

inline bool have_gnuplot() {
  static const bool found = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
  return found;
}


inline std::string provenance(const std::string& scene) {
  return "# debrisbox 0.1.0, scene " + scene + " (scenes/" + scene + ".json, hash 0123456789abcdef)\n";
}

inline void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

inline std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c, d, e);
  return buf;
}

// The profile CSVs as debrisbox 0.4.0 wrote them (h the section's top, no spread, no R^2): still drawn.
inline void write_profiles_before_the_depth_fit(const fs::path& dir, const std::string& scene) {
  std::string vp = provenance(scene) + "time_s,s_center_m,layer,z_mid_m,u_mean_m_per_s,count,u_takahashi_m_per_s\n";
  std::string pf = provenance(scene) +
                   "time_s,s_center_m,depth_m,count,surface_velocity_m_per_s,mean_velocity_m_per_s,"
                   "mean_to_surface,takahashi_residual,solid_fraction\n";
  for (int layer = 0; layer < 4; ++layer) {
    vp += "2.000000,50.0," + std::to_string(layer) + fmt(",%.6g,%.6g,10,0\n", 0.5 + layer, 2.0 + layer);
  }
  pf += "2.000000,50.0,4,40,8,4.8,0.6,0.2,0.6\n";
  write(dir / "velocity_profiles.csv", vp);
  write(dir / "profile_fits.csv", pf);
}

// A slope run: mean velocity, profiles with fits, a wall with its totals, elements and run-up,
// passes, head radii and a summary. `speed` scales the velocities so that two runs differ.
// The mean velocity, the flow metrics and the series of a slope run, 0 to 6 s.
inline void write_bulk_series(const fs::path& dir, const std::string& head, double speed) {
  std::string mv = head + "time_s,mean_speed_m_per_s,mean_flow_velocity_m_per_s\n";
  std::string fm = head +
                   "time_s,isolated,isolated_fraction,max_height_above_bed_m,velocity_roughness,"
                   "velocity_deviation_rms_m_per_s\n";
  std::string series = head +
                       "time_s,kinetic_energy_J_per_m,mean_speed_m_per_s,max_speed_m_per_s,front_m,contacts,"
                       "max_overlap_ratio,alive\n";
  for (int k = 0; k <= 60; ++k) {
    const double t = 0.1 * k;
    const double v = speed * std::sqrt(t);
    mv += fmt("%.6f,%.6g,%.6g\n", t, 1.05 * v, v);
    fm += fmt("%.6f,%.0f,%.6g,%.6g,0.2,0.5\n", t, std::floor(speed * t), speed * t / 1000.0, 1.0 + 0.1 * t);
    series += fmt("%.6f,%.6g,%.6g,%.6g,30,2000,0.19,1005\n", t, 1000.0 * v * v, 1.05 * v, 2.0 * v);
  }
  write(dir / "mean_velocity.csv", mv);
  write(dir / "flow_metrics.csv", fm);
  write(dir / "series.csv", series);
}

// Velocity profiles and their fits at 1.5, 3 and 4.5 s.
inline void write_profiles(const fs::path& dir, const std::string& head, double speed) {
  // Profiles as written since the depth is fitted: the layer's spread and whether it was fitted, and the
  // fit's depth h beside the section's top (depth_m, 0.5 m higher, so that a test can tell which is drawn).
  // t = 4.5 has no fit (empty cells, as written for too few fitted layers).
  std::string vp = head + "time_s,s_center_m,layer,z_mid_m,u_mean_m_per_s,count,u_std_m_per_s,fitted,u_takahashi_m_per_s\n";
  std::string pf = head +
                   "time_s,s_center_m,depth_m,count,surface_velocity_m_per_s,mean_velocity_m_per_s,"
                   "mean_to_surface,takahashi_residual,solid_fraction,takahashi_depth_m,r_squared,fitted_layers,"
                   "min_layer_count,flyers,max_top_m\n";
  for (double t : {1.5, 3.0, 4.5}) {
    const double h = 4.0 + t, us = speed * (3.0 + t);
    const bool fitted = t < 4.0;
    for (int layer = 0; layer < 7; ++layer) {
      const double z = (layer + 0.5) * h / 6.0;
      const double fit = z < h ? us * (1.0 - std::pow(1.0 - z / h, 1.5)) : us;
      // The top layer is empty, as in real profiles: count 0 and u 0, which must not be drawn; the one
      // below holds 2 particles, under the minimum of 5: drawn open, not fitted.
      const bool empty = layer == 6, sparse = layer == 5;
      vp += fmt("%.6f,50.0,", t) + std::to_string(layer) + fmt(",%.6g,%.6g,", z, empty ? 0.0 : 0.9 * fit + 1.0) +
            (empty ? "0," : sparse ? "2,0.5," : "12,1.5,") + (sparse || empty ? "0," : "1,") +
            (fitted ? fmt("%.6g", fit) : std::string()) + "\n";
    }
    pf += fmt("%.6f,50.0,%.6g,84,", t, h + 0.5) + (fitted ? fmt("%.6g", us) : std::string()) +
          fmt(",%.6g,", 0.6 * us) + (fitted ? "0.6,0.2," : ",,") + "0.6," + (fitted ? fmt("%.6g,0.95,", h) : ",,") +
          "5,5,1," + fmt("%.6g\n", h + 3.0);
  }
  write(dir / "velocity_profiles.csv", vp);
  write(dir / "profile_fits.csv", pf);
}

// Passes by radius class and the ranked radii of the head.
inline void write_segregation(const fs::path& dir, const std::string& head, double speed) {
  std::string pass = head + "radius_lo_m,radius_hi_m,count,mean_passes\n";
  for (int k = 0; k < 8; ++k) {
    pass += fmt("%.4f,%.4f,", 0.15 + 0.05 * k, 0.2 + 0.05 * k) + std::to_string(200 - 20 * k) +
            fmt(",%.6g\n", speed * (k - 3.5));
  }
  write(dir / "passes_by_radius.csv", pass);

  // Rank 20 has no final radius: fewer particles were mobile at the end.
  std::string hr = head + "rank,radius_initial_m,radius_final_m\n";
  for (int rank = 1; rank <= 20; ++rank) {
    hr += std::to_string(rank) + fmt(",%.4f,", 0.2 + 0.013 * ((rank * 7) % 11)) +
          (rank == 20 ? std::string() : fmt("%.4f", 0.5 - 0.01 * rank + 0.01 * ((rank * 3) % 5))) + "\n";
  }
  write(dir / "head_radii.csv", hr);
}

// The head's overturning, one row per 0.1 s.
inline void write_head_overturn(const fs::path& dir, const std::string& head, double speed) {
  // The head turns forward, then backward; it lays down a grain every row and lifts one every other row.
  std::string ho = head + "time_s,head_count,head_velocity_m_per_s,forward_rotation,shear_rate_per_s,laid_down,"
                          "lifted,through_down,through_up\n";
  for (int k = 0; k <= 60; ++k) {
    ho += fmt("%.6f,100,%.6g,%.6g,0.5,", 0.1 * k, speed, k < 30 ? 0.4 : -0.2) + std::to_string(k) + "," +
          std::to_string(k / 2) + "," + std::to_string(k / 4) + "," + std::to_string(k / 8) + "\n";
  }
  write(dir / "head_overturn.csv", ho);
}

// A wall probe named dam: totals, elements and run-up from 2 to 6 s.
inline void write_wall_probe(const fs::path& dir, const std::string& head, double speed) {
  const std::string wall_head = head.substr(0, head.size() - 1) + ", wall dam\n";
  std::string totals = wall_head +
                       "time_s,normal_force_mean_N_per_m,normal_force_peak_N_per_m,moment_mean_Nm_per_m,"
                       "moment_peak_Nm_per_m\n";
  std::string elements = wall_head + "time_s,element,x_m,y_m,fx_mean_N_per_m,fy_mean_N_per_m,normal_mean_N_per_m\n";
  std::string runup = wall_head + "time_s,band_count,max_runup_m,mean_along_wall_velocity_m_per_s\n";
  for (int k = 0; k <= 40; ++k) {
    const double t = 2.0 + 0.1 * k;
    const double f = k < 5 ? 0.0 : 1e6 * speed * (1.0 + std::sin(0.4 * k));
    totals += fmt("%.6f,%.6g,%.6g,%.6g,%.6g\n", t, f, 1.4 * f, 3.0 * f, 4.5 * f);
    for (int e = 0; e < 3; ++e) elements += fmt("%.6f,", t) + std::to_string(e) + fmt(",100,%.6g,0,0,0\n", e * 0.9);
    runup += fmt("%.6f,%.0f,%.6g,0\n", t, k < 5 ? 0.0 : 3.0, k < 5 ? 0.0 : 0.5 * k);
  }
  write(dir / "wall_dam.csv", totals);
  write(dir / "wall_dam_elements.csv", elements);
  write(dir / "wall_dam_runup.csv", runup);
}

// The summary.json of a slope run with a wall probe.
inline void write_slope_summary(const fs::path& dir, const std::string& scene, double speed) {
  write(dir / "summary.json",
        "{\"analysis\": {\"mean_flow_velocity_end_m_per_s\": 10.0,\n"
        " \"profiles\": [{\"time\": 1.5, \"depth_m\": 5.5, \"surface_velocity_m_per_s\": 4.5}],\n"
        " \"segregation\": {\"head_count\": 20,\n"
        "   \"initial\": {\"intercept_m\": 0.2873, \"mean_radius_m\": 0.3, \"slope_m_per_rank\": 0.0007},\n"
        "   \"final\": {\"intercept_m\": " +
            fmt("%.6g", 0.45 + 0.01 * speed) +
            ", \"mean_radius_m\": 0.4, \"slope_m_per_rank\": -0.009}},\n"
            " \"head_overturn\": {\"caterpillar_index\": 0.3333333333, \"through_index\": 0.3333333333},\n"
            " \"wall_design_estimates\": {\"dam\": {\"alpha\": 1.0, \"design_force_N_per_m\": 3500000.0,\n"
            "   \"upstream_velocity_m_per_s\": 12.0, \"upstream_depth_m\": 2.5, \"solid_fraction\": 0.35,\n"
            "   \"peak_to_design\": 4.0, \"mean_after_impact_to_design\": 1.5, \"time\": 3.5,\n"
            "   \"formula\": \"F = alpha rho v^2 h per unit width\"}}},\n"
            " \"scene\": {\"file\": \"scenes/" +
            scene + ".json\", \"hash\": \"0123456789abcdef\", \"name\": \"" + scene +
            "\"},\n"
            " \"program\": \"debrisbox\", \"version\": \"0.1.0\"}\n");
}

inline void write_slope_run(const fs::path& dir, const std::string& scene, double speed, bool with_summary = true) {
  const std::string head = provenance(scene);
  write_bulk_series(dir, head, speed);
  write_profiles(dir, head, speed);
  write_segregation(dir, head, speed);
  write_head_overturn(dir, head, speed);
  write_wall_probe(dir, head, speed);
  if (with_summary) write_slope_summary(dir, scene, speed);
}

// The deposition: mean velocity with the head sample (zero until the head reaches the sampling
// window), and a summary with a deposit.
inline void write_deposition_run(const fs::path& dir) {
  std::string mv = provenance("deposition") +
                   "time_s,mean_speed_m_per_s,mean_flow_velocity_m_per_s,head_sample_count,"
                   "head_sample_mean_velocity_m_per_s\n";
  for (int k = 0; k <= 40; ++k) {
    const double t = 6.5 + 0.25 * k;
    const int n = k < 10 ? 0 : 30;
    mv += fmt("%.6f,%.6g,%.6g,", t, 20.0 - 0.5 * k, 18.0 - 0.45 * k) + std::to_string(n) +
          fmt(",%.6g\n", n ? 25.0 - 0.6 * k : 0.0);
  }
  write(dir / "mean_velocity.csv", mv);
  write(dir / "summary.json",
        "{\"analysis\": {\"deposit\": {\"count\": 965, \"length_m\": 90.0}}, "
        "\"scene\": {\"name\": \"deposition\"}}\n");
}

struct Png {
  bool signature = false;
  std::uint32_t width = 0, height = 0;
  std::uintmax_t bytes = 0;
};

inline std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

inline Png read_png(const fs::path& path) {
  Png p;
  if (!fs::exists(path)) return p;
  const std::string data = read_file(path);
  p.bytes = data.size();
  if (data.size() < 24) return p;
  p.signature = data.compare(0, 8, "\x89PNG\r\n\x1a\n", 8) == 0 && data.compare(12, 4, "IHDR") == 0;
  p.width = be32(data, 16);
  p.height = be32(data, 20);
  return p;
}

inline void expect_png(const fs::path& path, int width, int height) {
  const Png p = read_png(path);
  EXPECT_TRUE(p.signature) << path << " is not a PNG";
  EXPECT_EQ(p.width, static_cast<std::uint32_t>(width)) << path;
  EXPECT_EQ(p.height, static_cast<std::uint32_t>(height)) << path;
  EXPECT_GT(p.bytes, 2048u) << path << " is too small to hold a plot";
}

inline int run_in(const fs::path& dir, const std::string& command) {
  const std::string line = "cd '" + dir.string() + "' && " + command + " > /dev/null 2>&1";
  const int status = std::system(line.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::set<std::string> names(const std::vector<PlotResult>& plots) {
  std::set<std::string> out;
  for (const PlotResult& p : plots) out.insert(p.name);
  return out;
}

inline std::string script_of(const std::vector<PlotResult>& plots, const std::string& name) {
  for (const PlotResult& p : plots) {
    if (p.name == name) return read_file(p.script);
  }
  ADD_FAILURE() << "no figure " << name;
  return {};
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A fresh directory per test, removed afterwards.
class PlotFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("debrisbox_plot_test_" + std::to_string(::getpid()) + "_" +
                                        info->test_suite_name() + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Everything in a plots folder must be a finished figure: no temp scripts, logs or half PNGs.
  void expect_only_figures(const fs::path& plots) {
    for (const auto& e : fs::directory_iterator(plots)) {
      const std::string f = e.path().filename().string();
      EXPECT_NE(f[0], '.') << "left behind: " << f;
      EXPECT_TRUE(e.path().extension() == ".png" || e.path().extension() == ".gp") << "unexpected: " << f;
    }
  }

  fs::path dir_;
};

inline const std::set<std::string> kSlopeFigures = {"mean_velocity", "velocity_profiles", "wall_force_dam",
                                             "wall_moment_dam", "wall_runup_dam", "passes", "head_radii",
                                             "head_overturn"};

}  // namespace debrisbox::plot_test
