// `debrisbox export csv RUN_DIR|CHECKPOINT [-o FILE]`: a run's state as a CSV table of disks (io/states/state_csv.h),
// which a scene's `particles.from_file` reads back bit for bit (docs/scene-format.md, "particles.from_file").
// From a run folder, its final state (checkpoints/final.ckpt); from a checkpoint file, that state. The file is
// written atomically, after a '#' provenance line (program version, scene and its hash, time, source).
#pragma once

#include <filesystem>
#include <string>

namespace debrisbox {

struct ExportOptions {
  std::string format = "csv";  // the one format so far
  std::string source;          // a run folder or a .ckpt file
  std::string output;          // empty: RUN_DIR/state.csv, or the checkpoint's path with the extension .csv
};

// The checkpoint `source` names: the file itself, or RUN_DIR/checkpoints/final.ckpt.
std::filesystem::path export_checkpoint_path(const std::filesystem::path& source);

// The command: writes the file, prints "exported N disks (time T s) to PATH"; exit 2 for a source that is
// neither a checkpoint nor a finished run folder (std::runtime_error, exit 1, for a damaged checkpoint).
int export_command(const ExportOptions& options);

}  // namespace debrisbox
