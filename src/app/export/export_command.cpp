#include "app/export/export_command.h"

#include <iostream>

#include "app/exit_status.h"
#include "common/format.h"
#include "io/atomic_file.h"
#include "io/states/checkpoint.h"
#include "io/states/state_csv.h"
#include "version.h"

namespace debrisbox {

namespace fs = std::filesystem;

fs::path export_checkpoint_path(const fs::path& source) {
  std::error_code ec;
  return fs::is_directory(source, ec) ? source / "checkpoints" / "final.ckpt" : source;
}

namespace {

fs::path default_output(const fs::path& source) {
  std::error_code ec;
  if (fs::is_directory(source, ec)) return source / "state.csv";
  fs::path out = source;
  return out.replace_extension(".csv");
}

std::string provenance(const Checkpoint& c, const fs::path& checkpoint) {
  return std::string("debrisbox ") + kVersion + ", scene " + c.scene_name + " (hash " + c.scene_hash + "), time " +
         format_double(c.time(), "%.17g") + " s, from " + checkpoint.string();
}

}  // namespace

int export_command(const ExportOptions& options) {
  const fs::path source(options.source);
  const fs::path checkpoint = export_checkpoint_path(source);
  std::error_code ec;
  if (!fs::is_regular_file(checkpoint, ec)) {
    std::cerr << "error: " << source.string()
              << (fs::is_directory(source, ec)
                      ? " has no checkpoints/final.ckpt (the final state of a finished run; export a checkpoint file "
                        "of the run instead)"
                      : " is neither a run folder nor a checkpoint file")
              << "\n";
    return kExitBadInput;
  }
  const Checkpoint c = read_checkpoint(checkpoint);
  const fs::path out = options.output.empty() ? default_output(source) : fs::path(options.output);
  write_file_atomically(out, format_state_csv(c, provenance(c, checkpoint)));
  std::size_t disks = 0;
  for (const std::uint8_t a : c.alive) disks += a ? 1 : 0;
  std::cout << "exported " << disks << " disks (time " << format_double(c.time()) << " s) to " << out.string() << "\n";
  return kExitDone;
}

}  // namespace debrisbox
