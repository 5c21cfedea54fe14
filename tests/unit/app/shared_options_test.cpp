// The options several commands share (src/app/shared_options.h), each added to a bare CLI11 command: its names, its
// help text (with the APPLIES_TO prefix when given), and the values a command line gives it. (Which commands take
// which: CommandLine.SharedOptionsHaveOneHelpTextEverywhere, command_line_test.cpp.)
#include "app/shared_options.h"

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

namespace debrisbox {
namespace {

void parse(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  app.parse(args);
}

TEST(SharedOptions, OutputNamesWhatAndItsDefault) {
  CLI::App app;
  std::string out;
  add_output_option(app, out, "the run's folder", "out/SCENE/");
  const CLI::Option* o = app.get_option("-o");
  EXPECT_TRUE(o->check_name("--output"));
  EXPECT_EQ(o->get_description(), "the run's folder (default out/SCENE/)");
  parse(app, {"--output", "runs/a"});
  EXPECT_EQ(out, "runs/a");
}

TEST(SharedOptions, OverridesRepeatAndSayWhatTheyApplyTo) {
  CLI::App app;
  std::vector<std::string> sets;
  add_overrides_option(app, sets);
  EXPECT_EQ(app.get_option("--set")->get_description(),
            "override a scene value: /json/pointer=value, or SCENE:/json/pointer=value for the scene of the chain named "
            "SCENE (repeatable)");
  parse(app, {"--set", "/time/end=2", "--set", "root:/particles/generator/seed=3"});
  EXPECT_EQ(sets, (std::vector<std::string>{"/time/end=2", "root:/particles/generator/seed=3"}));
  CLI::App scoped;
  std::vector<std::string> more;
  add_overrides_option(scoped, more, "lammps");
  EXPECT_EQ(scoped.get_option("--set")->get_description().rfind("lammps: override a scene value: ", 0), 0u);
}

TEST(SharedOptions, CacheJobsQuietAndNoRender) {
  CLI::App app;
  std::string cache;
  std::optional<int> jobs;
  bool quiet = false, no_render = false;
  add_cache_option(app, cache, "lammps");
  add_jobs_option(app, jobs);
  add_quiet_option(app, quiet);
  add_no_render_option(app, no_render, "no frames, video or plots");
  EXPECT_EQ(app.get_option("--cache")->get_description(), "lammps: folder for cached prerequisite states (default out/.cache/)");
  EXPECT_EQ(app.get_option("--jobs")->get_description(), "runs at once (default: one per core)");
  EXPECT_EQ(app.get_option("-q")->get_description(), std::string(kQuietLeavesOut));
  EXPECT_TRUE(app.get_option("-q")->check_name("--quiet"));
  EXPECT_EQ(app.get_option("--no-render")->get_description(), "no frames, video or plots");
  parse(app, {"--cache", "c", "-q"});
  EXPECT_EQ(cache, "c");
  EXPECT_FALSE(jobs.has_value()) << "none unless given: one per core";
  EXPECT_TRUE(quiet);
  EXPECT_FALSE(no_render);
  CLI::App again;
  std::optional<int> j;
  add_jobs_option(again, j);
  parse(again, {"--jobs", "3"});
  EXPECT_EQ(j, 3);
}

}  // namespace
}  // namespace debrisbox
