// Runs a demo scene of scenes/demos/ as a teacher would (the debrisbox program, in a scratch folder, without
// frames: the lesson's number does not depend on them) and hands back its summary.json, whose "lesson" block
// holds the measured number (observers/lesson_measure.h).
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "scenes/cli_fixture.h"

namespace debrisbox::testing {

struct DemoRun {
  int status = -1;
  std::string err;
  nlohmann::json summary;  // null when the run wrote none
  const nlohmann::json& measured() const { return summary.at("lesson").at("measured"); }
};

// `debrisbox scenes/demos/<name>.json --no-render -q -o <scratch>/<tag> ARGS`; `tag` names the run (a demo
// run at several --set values needs one folder each).
inline DemoRun run_demo(const ScratchDir& dir, const std::string& name, const std::string& args = "",
                        const std::string& tag = "run") {
  const CliResult r = run_cli(dir, "'" + source_path("scenes/demos/" + name + ".json") + "' --no-render -q -o '" +
                                       (dir / tag).string() + "' " + args);
  DemoRun d;
  d.status = r.status;
  d.err = r.err;
  const fs::path summary = dir / tag / "summary.json";
  if (fs::exists(summary)) d.summary = nlohmann::json::parse(slurp(summary));
  return d;
}

}  // namespace debrisbox::testing
