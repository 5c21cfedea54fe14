#include "app/run/resume.h"

#include <cstdio>
#include <iostream>

#include "common/format.h"
#include "common/scene_error.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

namespace {

// The run folder a checkpoint belongs to: RUN/checkpoints/x.ckpt -> RUN.
fs::path run_folder_of(const fs::path& file) {
  const fs::path parent = file.parent_path();
  return parent.filename() == "checkpoints" ? parent.parent_path() : parent;
}

// Why `c` cannot continue this run, or empty.
std::string unfit(const Checkpoint& c, const std::string& scene_hash, double end) {
  if (c.scene_hash != scene_hash) {
    return "a checkpoint of scene " + c.scene_name + " (hash " + c.scene_hash + ", program " + c.program_version +
           "), not of this one (hash " + scene_hash + ", program " + kVersion + ")";
  }
  if (c.time() > end + 0.5 * c.dt) return "a checkpoint at t = " + (format_double(c.time()) + " s") + ", after the end " + (format_double(end) + " s");
  return {};
}

}  // namespace

std::optional<ResumeChoice> newest_checkpoint(const fs::path& dir, const std::string& scene_hash, double end,
                                              std::string* skipped) {
  std::optional<ResumeChoice> best;
  std::error_code ec;
  const fs::path folder = dir / "checkpoints";
  if (!fs::is_directory(folder, ec)) return best;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const fs::path file = e.path();
    if (file.extension() != ".ckpt" || file.filename() == "last_good.ckpt") continue;
    try {
      Checkpoint c = read_checkpoint(file);
      const std::string why = unfit(c, scene_hash, end);
      if (!why.empty()) throw std::runtime_error(why);
      // The most steps wins; between equals, the file name decides, so the choice never depends on the
      // order the folder lists them in.
      if (!best || c.steps > best->checkpoint.steps || (c.steps == best->checkpoint.steps && file < best->file)) {
        best = ResumeChoice{std::move(c), file, dir};
      }
    } catch (const std::exception& err) {
      if (skipped) *skipped += "  skipped " + file.string() + ": " + err.what() + "\n";
    }
  }
  return best;
}

std::optional<ResumeChoice> choose_resume(const std::string& what, const fs::path& out_dir,
                                          const std::string& scene_hash, double end, bool quiet) {
  std::error_code ec;
  if (what == "auto" || fs::is_directory(what, ec)) {
    const fs::path dir = what == "auto" ? out_dir : fs::path(what);
    if (what == "auto" && !fs::is_directory(dir, ec)) {
      if (!quiet) std::cerr << "--resume auto: " << dir.string() << " does not exist yet: starting from the beginning\n";
      return std::nullopt;
    }
    std::string skipped;
    std::optional<ResumeChoice> best = newest_checkpoint(dir, scene_hash, end, &skipped);
    if (!quiet) {
      std::cerr << skipped;
      if (best) {
        std::cerr << "resuming from " << best->file.string() << " (t = " << (format_double(best->checkpoint.time()) + " s") << ")\n";
      } else {
        std::cerr << "--resume " << what << ": no checkpoint of this scene in " << (dir / "checkpoints").string()
                  << ": starting from the beginning\n";
      }
    }
    return best;
  }
  if (!fs::exists(what, ec)) {
    throw SceneError(what, "--resume", "a checkpoint file, a run folder or \"auto\"", "no such file or folder");
  }
  Checkpoint c;
  try {
    c = read_checkpoint(what);
  } catch (const std::exception& e) {
    throw SceneError(what, "--resume", "a readable debrisbox checkpoint", e.what());
  }
  const std::string why = unfit(c, scene_hash, end);
  if (!why.empty()) throw SceneError(what, "--resume", "a checkpoint of this scene up to its end " + (format_double(end) + " s"), why);
  return ResumeChoice{std::move(c), fs::path(what), run_folder_of(what)};
}

}  // namespace debrisbox
