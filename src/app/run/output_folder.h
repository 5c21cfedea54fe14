// The folder a run writes into. While the run goes it holds a lock (`.debrisbox.lock`, flock), so that a
// second run into the same folder is refused (or, for a prerequisite's cache folder, waits) instead of
// mixing files. What a killed run left there is recognised and cleared:
//  - temporary files of atomic writes and of the video (`.NAME.tmp.PID`, `.NAME.log.tmp.PID`) whose process
//    is gone: always;
//  - the partial snapshots.bin (`.snapshots.bin.partial`), the rolling checkpoint (checkpoints/auto.ckpt)
//    and the previous summary.json: when a run starts afresh (a resumed run continues from them).
// summary.json is written last, so a folder holds one exactly when its run finished.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace debrisbox {

class OutputFolder {
 public:
  // Creates `dir` and locks it. When another process holds the lock: `wait` waits for it (saying so unless
  // `quiet`), otherwise SceneError (exit 2) naming the folder and that process.
  OutputFolder(std::filesystem::path dir, bool wait, bool quiet);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  // Removes what a killed run left (see above); returns the files removed, relative to the folder.
  std::vector<std::string> clear_leftovers(bool fresh_start);
  const std::filesystem::path& path() const { return dir_; }

 private:
  std::filesystem::path dir_;
  int lock_fd_ = -1;
};

}  // namespace debrisbox
