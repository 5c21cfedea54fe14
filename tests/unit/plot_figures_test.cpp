// Plots of a run's analysis CSVs (src/plots/): synthetic run folders written here in the format
// debrisbox writes (headers copied from real outputs) are plotted, and the PNGs and the scripts
// beside them are checked. Tests that draw skip when gnuplot is not on PATH; the ones about
// inputs and errors that stop before drawing run everywhere.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "plots/plot_figures.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

bool have_gnuplot() {
  static const bool found = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
  return found;
}

#define REQUIRE_GNUPLOT() \
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not on PATH"

std::string provenance(const std::string& scene) {
  return "# debrisbox 0.1.0, scene " + scene + " (scenes/" + scene + ".json, hash 0123456789abcdef)\n";
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string fmt(const char* format, double a, double b = 0, double c = 0, double d = 0, double e = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, format, a, b, c, d, e);
  return buf;
}

// A slope run: mean velocity, profiles with fits, a wall with its totals, elements and run-up,
// passes, head radii and a summary. `speed` scales the velocities so that two runs differ.
void write_slope_run(const fs::path& dir, const std::string& scene, double speed, bool with_summary = true) {
  const std::string head = provenance(scene);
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

  std::string vp = head + "time_s,s_center_m,layer,z_mid_m,u_mean_m_per_s,count,u_takahashi_m_per_s\n";
  std::string pf = head +
                   "time_s,s_center_m,depth_m,count,surface_velocity_m_per_s,mean_velocity_m_per_s,"
                   "mean_to_surface,takahashi_residual,solid_fraction\n";
  for (double t : {1.5, 3.0, 4.5}) {
    const double h = 4.0 + t, us = speed * (3.0 + t);
    for (int layer = 0; layer < 7; ++layer) {
      const double z = (layer + 0.5) * h / 6.0;
      const double fit = z < h ? us * (1.0 - std::pow(1.0 - z / h, 1.5)) : us;
      // The top layer is empty, as in real profiles: count 0 and u 0, which must not be drawn.
      const bool empty = layer == 6;
      vp += fmt("%.6f,50.0,", t) + std::to_string(layer) + fmt(",%.6g,%.6g,", z, empty ? 0.0 : 0.9 * fit + 1.0) +
            (empty ? "0" : "12") + fmt(",%.6g\n", fit);
    }
    pf += fmt("%.6f,50.0,%.6g,84,%.6g,", t, h, us) + fmt("%.6g,0.6,0.2,0.6\n", 0.6 * us);
  }
  write(dir / "velocity_profiles.csv", vp);
  write(dir / "profile_fits.csv", pf);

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

  const std::string wall_head = provenance(scene).substr(0, provenance(scene).size() - 1) + ", wall dam\n";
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

  if (with_summary) {
    write(dir / "summary.json",
          "{\"analysis\": {\"mean_flow_velocity_end_m_per_s\": 10.0,\n"
          " \"profiles\": [{\"time\": 1.5, \"depth_m\": 5.5, \"surface_velocity_m_per_s\": 4.5}],\n"
          " \"segregation\": {\"head_count\": 20,\n"
          "   \"initial\": {\"intercept_m\": 0.2873, \"mean_radius_m\": 0.3, \"slope_m_per_rank\": 0.0007},\n"
          "   \"final\": {\"intercept_m\": " +
              fmt("%.6g", 0.45 + 0.01 * speed) +
              ", \"mean_radius_m\": 0.4, \"slope_m_per_rank\": -0.009}},\n"
              " \"wall_design_estimates\": {\"dam\": {\"alpha\": 1.0, \"design_force_N_per_m\": 3500000.0,\n"
              "   \"formula\": \"F = alpha rho v^2 h per unit width\"}}},\n"
              " \"scene\": {\"file\": \"scenes/" +
              scene + ".json\", \"hash\": \"0123456789abcdef\", \"name\": \"" + scene +
              "\"},\n"
              " \"program\": \"debrisbox\", \"version\": \"0.1.0\"}\n");
  }
}

// The deposition: mean velocity with the head sample (zero until the head reaches the sampling
// window), and a summary with a deposit.
void write_deposition_run(const fs::path& dir) {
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

std::uint32_t be32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}

Png read_png(const fs::path& path) {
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

void expect_png(const fs::path& path, int width, int height) {
  const Png p = read_png(path);
  EXPECT_TRUE(p.signature) << path << " is not a PNG";
  EXPECT_EQ(p.width, static_cast<std::uint32_t>(width)) << path;
  EXPECT_EQ(p.height, static_cast<std::uint32_t>(height)) << path;
  EXPECT_GT(p.bytes, 2048u) << path << " is too small to hold a plot";
}

int run_in(const fs::path& dir, const std::string& command) {
  const std::string line = "cd '" + dir.string() + "' && " + command + " > /dev/null 2>&1";
  const int status = std::system(line.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::set<std::string> names(const std::vector<PlotResult>& plots) {
  std::set<std::string> out;
  for (const PlotResult& p : plots) out.insert(p.name);
  return out;
}

std::string script_of(const std::vector<PlotResult>& plots, const std::string& name) {
  for (const PlotResult& p : plots) {
    if (p.name == name) return read_file(p.script);
  }
  ADD_FAILURE() << "no figure " << name;
  return {};
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A fresh directory per test, removed afterwards.
class PlotFiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("debrisbox_plot_test_" + std::to_string(::getpid()) + "_" + info->name());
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

const std::set<std::string> kSlopeFigures = {"mean_velocity", "velocity_profiles", "wall_force_dam",
                                             "wall_moment_dam", "wall_runup_dam", "passes", "head_radii"};

TEST_F(PlotFiguresTest, PlotRunDrawsEveryFigureAsAPngOfTheStatedSize) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "wet";
  write_slope_run(run, "synth_wet", 5.0);
  const std::vector<PlotResult> plots = plot_run(run.string(), 640, 480);
  EXPECT_EQ(names(plots), kSlopeFigures);
  for (const PlotResult& p : plots) {
    EXPECT_EQ(fs::path(p.png), run / "plots" / (p.name + ".png"));
    EXPECT_EQ(fs::path(p.script), run / "plots" / (p.name + ".gp"));
    expect_png(p.png, 640, 480);
    EXPECT_TRUE(fs::is_regular_file(p.script)) << p.script;
  }
  expect_only_figures(run / "plots");
}

TEST_F(PlotFiguresTest, DefaultSizeIs900By600) {
  REQUIRE_GNUPLOT();
  write_deposition_run(dir_);
  const std::vector<PlotResult> plots = plot_run(dir_.string());
  ASSERT_EQ(plots.size(), 1u);
  expect_png(plots[0].png, 900, 600);
}

TEST_F(PlotFiguresTest, ScriptsAreSelfContainedAndRedrawFromThePlotsFolder) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "wet";
  write_slope_run(run, "synth_wet", 5.0);
  const std::vector<PlotResult> plots = plot_run(run.string(), 700, 500);
  ASSERT_FALSE(plots.empty());
  for (const PlotResult& p : plots) {
    const std::string gp = read_file(p.script);
    EXPECT_TRUE(contains(gp, "set terminal pngcairo size 700,500")) << p.name;
    EXPECT_TRUE(contains(gp, "set output '" + p.name + ".png'")) << p.name;
    EXPECT_TRUE(contains(gp, "set datafile separator ','")) << p.name;
    EXPECT_TRUE(contains(gp, "set datafile commentschars '#'")) << p.name;
    EXPECT_TRUE(contains(gp, "'../")) << p.name << " does not read the run's CSVs by relative path";
    EXPECT_FALSE(contains(gp, dir_.string())) << p.name << " names an absolute path";
    EXPECT_TRUE(contains(gp, "set xlabel") && contains(gp, "set ylabel") && contains(gp, "set title")) << p.name;

    fs::remove(p.png);
    EXPECT_EQ(run_in(run / "plots", "gnuplot " + p.name + ".gp"), 0) << p.name;
    expect_png(p.png, 700, 500);
  }
  // A moved run folder keeps working plots: the scripts depend only on the folder's layout.
  const fs::path moved = dir_ / "moved";
  fs::rename(run, moved);
  fs::remove(moved / "plots" / "passes.png");
  EXPECT_EQ(run_in(moved / "plots", "gnuplot passes.gp"), 0);
  expect_png(moved / "plots" / "passes.png", 700, 500);
}

TEST_F(PlotFiguresTest, FiguresNameTheirFigureNumberSceneUnitsAndFittedValues) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "wet";
  write_slope_run(run, "synth_wet", 5.0);
  const std::vector<PlotResult> plots = plot_run(run.string(), 640, 480);

  const std::string mv = script_of(plots, "mean_velocity");
  EXPECT_TRUE(contains(mv, "Fig. 12") && contains(mv, "synth_wet"));
  EXPECT_TRUE(contains(mv, "'time t (s)'") && contains(mv, "(m/s)'"));
  EXPECT_FALSE(contains(mv, "head_sample"));

  // u_s and h of each time come from profile_fits.csv (t = 3: h = 7, u_s = 5 * 6), and the
  // points exclude the empty layers.
  const std::string vp = script_of(plots, "velocity_profiles");
  EXPECT_TRUE(contains(vp, "Figs 5, 6"));
  EXPECT_TRUE(contains(vp, "us * (1 - (1 - z/h)**1.5)"));
  EXPECT_TRUE(contains(vp, "t2 = 3; us2 = 30; h2 = 7"));
  EXPECT_TRUE(contains(vp, "t3 = 4.5;"));
  EXPECT_TRUE(contains(vp, "column('count') > 0"));
  EXPECT_TRUE(contains(vp, "'flow velocity u (m/s)'") && contains(vp, "'height above the bed z (m)'"));

  const std::string force = script_of(plots, "wall_force_dam");
  EXPECT_TRUE(contains(force, "Fig. 17"));
  EXPECT_TRUE(contains(force, "F_design = 3.5  # MN/m"));
  EXPECT_TRUE(contains(force, "design estimate"));
  EXPECT_TRUE(contains(force, "'../wall_dam.csv'"));
  EXPECT_TRUE(contains(force, "(MN/m)'"));
  const std::string moment = script_of(plots, "wall_moment_dam");
  EXPECT_TRUE(contains(moment, "Fig. 18") && contains(moment, "moment_mean_Nm_per_m"));
  EXPECT_TRUE(contains(script_of(plots, "wall_runup_dam"), "'../wall_dam_runup.csv'"));

  EXPECT_TRUE(contains(script_of(plots, "passes"), "Fig. 26"));
  const std::string hr = script_of(plots, "head_radii");
  EXPECT_TRUE(contains(hr, "Figs 27-30"));
  EXPECT_TRUE(contains(hr, "a_initial = 0.2873; b_initial = 0.0007"));
  EXPECT_TRUE(contains(hr, "a_final = 0.5; b_final = -0.009"));
  EXPECT_TRUE(contains(hr, "n_head = 20"));
}

TEST_F(PlotFiguresTest, DepositionAddsTheHeadSampleVelocityAsFig24) {
  REQUIRE_GNUPLOT();
  write_deposition_run(dir_);
  const std::vector<PlotResult> plots = plot_run(dir_.string(), 640, 480);
  ASSERT_EQ(names(plots), std::set<std::string>{"mean_velocity"});
  const std::string gp = script_of(plots, "mean_velocity");
  EXPECT_TRUE(contains(gp, "Fig. 24") && contains(gp, "(deposition)"));
  // Rows without a head sample are left out rather than drawn as zero velocity.
  EXPECT_TRUE(contains(gp, "column('head_sample_count') > 0 ? column('head_sample_mean_velocity_m_per_s') : NaN"));
  expect_png(plots[0].png, 640, 480);
}

TEST_F(PlotFiguresTest, WithoutSummaryTheSceneComesFromTheProvenanceAndLinesFromTheCsv) {
  REQUIRE_GNUPLOT();
  const fs::path run = dir_ / "folder_name";
  write_slope_run(run, "from_provenance", 2.0, /*with_summary=*/false);
  const std::vector<PlotResult> plots = plot_run(run.string(), 640, 480);
  // No design estimate without the summary, but the wall's measurements are still drawn.
  EXPECT_EQ(names(plots), kSlopeFigures);
  EXPECT_TRUE(contains(script_of(plots, "mean_velocity"), "(from_provenance)"));
  EXPECT_FALSE(contains(script_of(plots, "wall_force_dam"), "F_design"));
  const std::string hr = script_of(plots, "head_radii");
  EXPECT_TRUE(contains(hr, "a_initial = ") && contains(hr, "a_final = "));
}

TEST_F(PlotFiguresTest, PlotComparisonDrawsBothRunsWithRelativePaths) {
  REQUIRE_GNUPLOT();
  write_slope_run(dir_ / "dry", "synth_dry", 8.0);
  write_slope_run(dir_ / "wet", "synth_wet", 5.0);
  const fs::path out = dir_ / "compare";
  const std::vector<PlotResult> plots =
      plot_comparison((dir_ / "dry").string(), (dir_ / "wet").string(), out.string(), 800, 500);
  EXPECT_EQ(names(plots),
            (std::set<std::string>{"comparison_mean_velocity", "comparison_head_radii", "comparison_scattering"}));
  for (const PlotResult& p : plots) {
    EXPECT_EQ(fs::path(p.png).parent_path(), out / "plots");
    expect_png(p.png, 800, 500);
    const std::string gp = read_file(p.script);
    EXPECT_TRUE(contains(gp, "synth_dry") && contains(gp, "synth_wet")) << p.name;
    EXPECT_TRUE(contains(gp, "'../../dry/") && contains(gp, "'../../wet/")) << p.name;
    fs::remove(p.png);
    EXPECT_EQ(run_in(out / "plots", "gnuplot " + p.name + ".gp"), 0) << p.name;
    expect_png(p.png, 800, 500);
  }
  expect_only_figures(out / "plots");
  EXPECT_TRUE(contains(script_of(plots, "comparison_mean_velocity"), "Fig. 12"));
  // Fig. 31: one initial line (the runs start alike) and both final ones.
  const std::string hr = script_of(plots, "comparison_head_radii");
  EXPECT_TRUE(contains(hr, "Fig. 31"));
  EXPECT_TRUE(contains(hr, "a_initial = 0.2873"));
  EXPECT_FALSE(contains(hr, "a_initial_b"));
  EXPECT_TRUE(contains(hr, "a_final_a = 0.53") && contains(hr, "a_final_b = 0.5;"));
  EXPECT_TRUE(contains(script_of(plots, "comparison_scattering"), "'isolated'"));
}

TEST_F(PlotFiguresTest, RunWithoutInputsGivesNoPlots) {
  // No gnuplot needed: nothing is drawn. Nor is a plots folder made.
  EXPECT_TRUE(plot_run(dir_.string()).empty());
  write(dir_ / "summary.json", "{\"scene\": {\"name\": \"empty\"}, \"analysis\": {}}\n");
  EXPECT_TRUE(plot_run(dir_.string()).empty());
  fs::create_directories(dir_ / "other");
  EXPECT_TRUE(plot_comparison(dir_.string(), (dir_ / "other").string(), dir_.string()).empty());
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(PlotFiguresTest, MissingRunFolderThrows) {
  EXPECT_THROW(plot_run((dir_ / "no_such_run").string()), std::runtime_error);
  EXPECT_THROW(plot_comparison((dir_ / "a").string(), (dir_ / "b").string(), dir_.string()), std::runtime_error);
}

TEST_F(PlotFiguresTest, CsvWithoutANeededColumnThrowsNamingFileAndColumn) {
  write(dir_ / "mean_velocity.csv", provenance("x") + "time_s,mean_speed_m_per_s\n0,1\n0.1,2\n");
  try {
    plot_run(dir_.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "mean_velocity.csv")) << e.what();
    EXPECT_TRUE(contains(e.what(), "mean_flow_velocity_m_per_s")) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "plots"));
}

TEST_F(PlotFiguresTest, NonNumericCellThrowsWithItsLine) {
  write(dir_ / "passes_by_radius.csv",
        provenance("x") + "radius_lo_m,radius_hi_m,count,mean_passes\n0.15,0.2,78,4\n0.2,0.25,oops,3\n");
  try {
    plot_run(dir_.string());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), "passes_by_radius.csv line 4")) << e.what();
  }
}

TEST_F(PlotFiguresTest, UnreadableCsvPathThrows) {
  // A CSV path that exists but is not a readable file is a broken run, not a figure to leave out.
  fs::create_directories(dir_ / "head_radii.csv");
  EXPECT_THROW(plot_run(dir_.string()), std::runtime_error);
  fs::remove(dir_ / "head_radii.csv");
  write(dir_ / "summary.json", "{\"scene\": ");
  EXPECT_THROW(plot_run(dir_.string()), std::runtime_error);
}

TEST_F(PlotFiguresTest, GnuplotFailureThrowsWithTheScriptAndKeepsTheEarlierPng) {
  REQUIRE_GNUPLOT();
  const fs::path plots = dir_ / "plots";
  const std::string good = "set xlabel 'x (m)'\nset ylabel 'y (m)'\nplot sin(x) title 'sin'\n";
  const PlotResult first = render_gnuplot(plots.string(), "fig", good, 320, 240);
  expect_png(first.png, 320, 240);
  const std::string before = read_file(first.png);

  try {
    render_gnuplot(plots.string(), "fig", "plot sin(x) with no_such_style\n", 320, 240);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), (plots / "fig.gp").string())) << e.what();
    // gnuplot's own message, pointing into the user's script rather than the temp copy run.
    EXPECT_TRUE(contains(e.what(), "\"fig.gp\"")) << e.what();
  }
  EXPECT_EQ(read_file(first.png), before);
  EXPECT_TRUE(contains(read_file(plots / "fig.gp"), "no_such_style")) << "the failed script is kept to debug";
  expect_only_figures(plots);
}

TEST_F(PlotFiguresTest, ScriptReadingAMissingCsvThrows) {
  REQUIRE_GNUPLOT();
  const fs::path plots = dir_ / "plots";
  EXPECT_THROW(render_gnuplot(plots.string(), "broken", "plot '../no_such.csv' using 1:2 with lines\n", 320, 240),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(plots / "broken.png"));
  expect_only_figures(plots);
}

TEST_F(PlotFiguresTest, RejectsBadSizesAndNames) {
  EXPECT_THROW(plot_run(dir_.string(), 0, 600), std::invalid_argument);
  EXPECT_THROW(plot_run(dir_.string(), 900, 100000), std::invalid_argument);
  EXPECT_THROW(render_gnuplot(dir_.string(), "../escape", "plot x\n", 320, 240), std::invalid_argument);
  EXPECT_THROW(render_gnuplot(dir_.string(), "", "plot x\n", 320, 240), std::invalid_argument);
}

}  // namespace
}  // namespace debrisbox
