// libFuzzer harness: the scene loader (load_scene_text) with `--set` overrides (parse_override).
//
// Input: the scene's JSON text, optionally followed by a NUL byte and override lines ("/json/pointer=value",
// one per '\n'-separated line; empty lines are skipped, at most kMaxOverrides are used). A NUL cannot occur in
// valid JSON, so the split never hides a scene the loader would accept.
//
// Expected failure: SceneError, and only that. Anything else escaping (std::logic_error from the JSON reader,
// an nlohmann exception, ...), a crash, a hang or a sanitizer report is a bug. A scene that loads must also
// load again from its effective JSON (Scene::canonical_json, what summary.json records and the cache key
// hashes) to the same effective JSON, as tests/unit/scene/load_scene_test.cpp states for one scene.
//
// No side effects: nothing is written. `start.from` is resolved against the directory of "fuzz.json", i.e.
// the working directory, and checked with a stat() only (tests/fuzz/run.sh runs the harness in scenes/, so
// that the paper's chained scenes, e.g. "from": "compaction.json", resolve as they do beside their files).
// The loader does not generate particles or split walls, so a huge generator count or wall polyline costs
// nothing here (it does in `debrisbox check` and in the run that follow).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "common/scene_error.h"
#include "scene/load_scene.h"

namespace {

constexpr char kSeparator = '\0';
constexpr std::size_t kMaxOverrides = 8;
const std::string kFile = "fuzz.json";

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scene_loader: %s\n%s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t separator = input.find(kSeparator);
  const std::string text(input.substr(0, separator));

  debrisbox::Scene scene;
  try {
    std::vector<debrisbox::Override> overrides;
    if (separator != std::string_view::npos) {
      std::size_t begin = separator + 1;
      while (begin < input.size() && overrides.size() < kMaxOverrides) {
        std::size_t end = input.find('\n', begin);
        if (end == std::string_view::npos) end = input.size();
        if (end > begin) overrides.push_back(debrisbox::parse_override(std::string(input.substr(begin, end - begin))));
        begin = end + 1;
      }
    }
    scene = debrisbox::load_scene_text(text, kFile, overrides);
  } catch (const debrisbox::SceneError&) {
    return 0;  // refused with a message: the expected outcome for most inputs
  }

  // Accepted: the effective scene must load again, to itself.
  try {
    const debrisbox::Scene again = debrisbox::load_scene_text(scene.canonical_json, kFile);
    if (again.canonical_json != scene.canonical_json) {
      fail("the effective JSON of an accepted scene loads to a different effective JSON",
           "first:  " + scene.canonical_json + "\nsecond: " + again.canonical_json);
    }
  } catch (const debrisbox::SceneError& e) {
    fail("the effective JSON of an accepted scene is refused", std::string(e.what()) + "\n" + scene.canonical_json);
  }
  return 0;
}
