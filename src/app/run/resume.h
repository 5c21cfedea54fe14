// Which checkpoint a run continues from (`--resume`):
//   FILE  a checkpoint of this scene (anything else is refused, exit 2, saying why);
//   DIR   the newest valid checkpoint of this scene in DIR/checkpoints;
//   auto  the same in the run's output folder.
// Valid: a debrisbox checkpoint of this program's format, of this scene (same hash: same scene, chain and
// program version), not after the end time. last_good.ckpt (a watchdog's) is never chosen. A folder without
// one means the run starts from the beginning (said on stderr).
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "io/states/checkpoint.h"

namespace debrisbox {

struct ResumeChoice {
  Checkpoint checkpoint;
  std::filesystem::path file;     // the checkpoint's file
  std::filesystem::path run_dir;  // the folder of the run that wrote it (frames and snapshots.bin are there)
};

// `what`: FILE, DIR or "auto"; `out_dir`: the run's output folder; `end`: the run's end time (s).
// Throws SceneError (file `what`, path "--resume") for a FILE that cannot be resumed or a missing DIR.
std::optional<ResumeChoice> choose_resume(const std::string& what, const std::filesystem::path& out_dir,
                                          const std::string& scene_hash, double end, bool quiet);

// The checkpoint of `scene_hash` with the most steps in `dir`/checkpoints that is not after `end`;
// nothing when there is none. `skipped` collects a line for each file passed over and why.
std::optional<ResumeChoice> newest_checkpoint(const std::filesystem::path& dir, const std::string& scene_hash,
                                              double end, std::string* skipped = nullptr);

}  // namespace debrisbox
