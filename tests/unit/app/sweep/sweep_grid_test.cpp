// The grid of a sweep (src/app/sweep/sweep_grid.h): value lists split outside JSON brackets and strings, every
// combination in --set order with the seeds of a point together, stable folder names, and the refusals.
#include "app/sweep/sweep_grid.h"

#include <gtest/gtest.h>

#include "common/scene_error.h"

namespace debrisbox {
namespace {

TEST(SweepGrid, ValuesSplitAtCommasOutsideBracketsBracesAndStrings) {
  EXPECT_EQ(split_value_list("1e-4,2e-4"), (std::vector<std::string>{"1e-4", "2e-4"}));
  EXPECT_EQ(split_value_list("[0,-9.81],[0,-5]"), (std::vector<std::string>{"[0,-9.81]", "[0,-5]"}));
  EXPECT_EQ(split_value_list(R"({"a": 1, "b": [2, 3]},"x,y",plain)"),
            (std::vector<std::string>{R"({"a": 1, "b": [2, 3]})", R"("x,y")", "plain"}));
  EXPECT_EQ(split_value_list(R"("a\",b",c)"), (std::vector<std::string>{R"("a\",b")", "c"}));
  EXPECT_EQ(split_value_list("[]"), (std::vector<std::string>{"[]"}));
  EXPECT_EQ(split_value_list(""), (std::vector<std::string>{""}));
}

TEST(SweepGrid, AParameterKeepsItsScenePointerAndValues) {
  const SweepParameter p = parse_sweep_parameter("compaction:/particles/generator/seed=1,2,3");
  EXPECT_EQ(p.scene, "compaction");
  EXPECT_EQ(p.pointer, "/particles/generator/seed");
  EXPECT_EQ(p.values, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(p.label(), "compaction:/particles/generator/seed");
  const Override o = p.at(1);
  EXPECT_EQ(o.scene, "compaction");
  EXPECT_EQ(o.pointer, "/particles/generator/seed");
  EXPECT_EQ(o.value, "2");
  EXPECT_EQ(parse_sweep_parameter("/description=a=b,c").values, (std::vector<std::string>{"a=b", "c"}));
}

TEST(SweepGrid, MalformedOrEmptyListsAreRefused) {
  for (const char* bad : {"time/end=1,2", "/time/end", "/time/end=", "/time/end=1,,2", "/time/end=1,", ":/time/end=1",
                          "a=b:/time/end=1", "/time/e~2nd=1"}) {
    try {
      parse_sweep_parameter(bad);
      ADD_FAILURE() << "accepted " << bad;
    } catch (const SceneError& e) {
      EXPECT_EQ(e.json_path(), "--set") << bad;
      EXPECT_NE(e.found().find(bad), std::string::npos) << "the message shows the text given: " << e.what();
    }
  }
  EXPECT_THROW(parse_sweep_parameters({"/time/end=1", "/time/end=2,3"}), SceneError);
  EXPECT_NO_THROW(parse_sweep_parameters({"/time/end=1", "other:/time/end=2,3"}));
}

TEST(SweepGrid, EveryCombinationTheFirstSlowestWithEachPointsSeedsTogether) {
  const std::vector<SweepParameter> params = parse_sweep_parameters({"/a=1,2", "/b=x,y,z"});
  const std::vector<SweepRun> runs = sweep_runs(params, 2);
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].folder, "run-000");
  EXPECT_EQ(runs[11].folder, "run-011");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    EXPECT_EQ(runs[k].index, k);
    EXPECT_EQ(runs[k].point, k / 2);
    EXPECT_EQ(runs[k].seed_offset, static_cast<int>(k % 2));
    EXPECT_EQ(runs[k].values, (std::vector<std::size_t>{k / 6, (k / 2) % 3}));
  }
  const std::vector<Override> o = run_overrides(params, runs[7]);  // point 3: a=2, b=x
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].pointer + "=" + o[0].value, "/a=2");
  EXPECT_EQ(o[1].pointer + "=" + o[1].value, "/b=x");
}

TEST(SweepGrid, FolderNamesWidenPastAThousandRuns) {
  const std::vector<SweepRun> none = sweep_runs({}, 1);
  ASSERT_EQ(none.size(), 1u) << "no --set: one run of the scene as it is";
  EXPECT_EQ(none[0].folder, "run-000");
  const std::vector<SweepRun> many = sweep_runs(parse_sweep_parameters({"/a=1,2"}), 600);
  EXPECT_EQ(many.front().folder, "run-0000");
  EXPECT_EQ(many.back().folder, "run-1199");
}

TEST(SweepGrid, ZippedListsGiveOnePointPerPositionAndMustBeOfOneLength) {
  const std::vector<SweepParameter> p = parse_sweep_parameters({"/a=1,2,3", "/b=x,y,z"});
  const std::vector<SweepRun> runs = sweep_runs(p, 2, true);
  ASSERT_EQ(runs.size(), 6u);
  EXPECT_EQ(runs[2].point, 1u);
  EXPECT_EQ(runs[2].values, (std::vector<std::size_t>{1, 1}));
  EXPECT_EQ(runs[5].values, (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(runs[5].seed_offset, 1);
  EXPECT_EQ(runs[5].folder, "run-005");
  try {
    sweep_runs(parse_sweep_parameters({"/a=1,2,3", "/b=x,y"}), 1, true);
    ADD_FAILURE() << "lists of two lengths zipped";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("with --zip, lists of one length (3 values, as \"/a\"), found \"/b\" with 2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace debrisbox
