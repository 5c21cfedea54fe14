// Files appended over a run that survive a kill (src/io/partial_file.h): written under `.NAME.partial`
// until commit(), continued from a checkpoint's point either from the killed run's own partial file (cut
// back to the point) or from another file that starts with the same bytes, and refused, saying what each
// candidate held, when none does.
#include "io/partial_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "io/content_hash.h"
#include "unit/support/temp_dir.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;
using test_support::TempDir;

ResumePoint point_of(const std::string& bytes) { return {bytes.size(), fnv1a64(bytes)}; }

TEST(PartialFile, WritesUnderTheHiddenNameUntilCommit) {
  const TempDir dir("debrisbox_partial");
  const fs::path final_path = dir / "out" / "snapshots.bin";
  EXPECT_EQ(PartialFile::partial_path(final_path), dir / "out" / ".snapshots.bin.partial");
  {
    PartialFile f(final_path);  // creates the folder too
    EXPECT_EQ(f.point().length, 0u);
    EXPECT_EQ(f.point().hash, kFnv1a64OffsetBasis);
    f.write("abc");
    f.write(std::string("\0def", 4));
    EXPECT_EQ(f.point().length, 7u);
    EXPECT_EQ(f.point().hash, fnv1a64(std::string("abc\0def", 7)));
    f.sync();
    EXPECT_FALSE(fs::exists(final_path));
    EXPECT_EQ(read_file(PartialFile::partial_path(final_path)), std::string("abc\0def", 7));
    f.commit();
    EXPECT_EQ(read_file(final_path), std::string("abc\0def", 7));
    EXPECT_FALSE(fs::exists(PartialFile::partial_path(final_path)));
    EXPECT_THROW(f.write("late"), std::runtime_error);
    EXPECT_THROW(f.commit(), std::runtime_error);
  }
  // Abandoned (a killed run): the partial file stays for a resume, the final one is untouched.
  {
    PartialFile f(final_path);
    f.write("second run");
  }
  EXPECT_EQ(read_file(PartialFile::partial_path(final_path)), "second run");
  EXPECT_EQ(read_file(final_path), std::string("abc\0def", 7));
}

TEST(PartialFile, ResumesFromItsOwnPartialFileCuttingWhatCameAfterThePoint) {
  const TempDir dir("debrisbox_partial");
  const fs::path final_path = dir / "snapshots.bin";
  ResumePoint at_checkpoint;
  {
    PartialFile f(final_path);
    f.write("frame0 frame1 ");
    at_checkpoint = f.point();   // the checkpoint is written here
    f.write("frame2 frame3-cut");  // then the run is killed
  }
  const fs::path partial = PartialFile::partial_path(final_path);
  {
    PartialFile f(final_path, at_checkpoint, {partial});
    EXPECT_EQ(read_file(partial), "frame0 frame1 ");  // cut back to the point
    EXPECT_EQ(f.point().length, at_checkpoint.length);
    f.write("frame2 frame3");
    EXPECT_EQ(f.point().length, 27u);
    EXPECT_EQ(f.point().hash, fnv1a64("frame0 frame1 frame2 frame3"));  // the hash continues
    f.commit();
  }
  EXPECT_EQ(read_file(final_path), "frame0 frame1 frame2 frame3");
}

TEST(PartialFile, ResumesFromAnotherFilesPrefixLeavingThatFileAlone) {
  const TempDir dir("debrisbox_partial");
  // A finished run elsewhere, and the checkpoint's point inside it.
  const fs::path finished = dir / "first" / "snapshots.bin";
  write_file_atomically(finished, "frame0 frame1 frame2 frame3");
  const ResumePoint p = point_of("frame0 frame1 ");
  const fs::path final_path = dir / "second" / "snapshots.bin";
  {
    // The own partial file does not exist: the finished file is the first source that holds the bytes.
    PartialFile f(final_path, p, {PartialFile::partial_path(final_path), finished});
    f.write("other2");
    f.commit();
  }
  EXPECT_EQ(read_file(final_path), "frame0 frame1 other2");
  EXPECT_EQ(read_file(finished), "frame0 frame1 frame2 frame3");
}

TEST(PartialFile, TheFirstMatchingSourceWins) {
  const TempDir dir("debrisbox_partial");
  write_file_atomically(dir / "a.bin", "XXXXXXXXXXXXXXXXX");  // long enough, other bytes
  write_file_atomically(dir / "b.bin", "head-tail-b");
  write_file_atomically(dir / "c.bin", "head-tail-c");
  PartialFile f(dir / "out.bin", point_of("head-"), {dir / "a.bin", dir / "b.bin", dir / "c.bin"});
  f.commit();
  EXPECT_EQ(read_file(dir / "out.bin"), "head-");
}

TEST(PartialFile, NoMatchingSourceListsWhatEachHeld) {
  const TempDir dir("debrisbox_partial");
  write_file_atomically(dir / "short.bin", "fra");
  write_file_atomically(dir / "other.bin", "FRAME0 frame1 frame2");
  const fs::path final_path = dir / "snapshots.bin";
  try {
    PartialFile f(final_path, point_of("frame0 frame1 "), {dir / "missing.bin", dir / "short.bin", dir / "other.bin"});
    FAIL() << "continued from a file that does not hold the bytes";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cannot continue " + final_path.string() + " from 14 bytes: no file holds them"),
              std::string::npos) << m;
    EXPECT_NE(m.find("\n  " + (dir / "missing.bin").string() + ": missing"), std::string::npos) << m;
    EXPECT_NE(m.find("\n  " + (dir / "short.bin").string() + ": 3 bytes, fewer than the 14 the checkpoint continues from"),
              std::string::npos) << m;
    EXPECT_NE(m.find("\n  " + (dir / "other.bin").string() +
                     ": its first 14 bytes are not the ones the checkpoint saw (written by another run)"),
              std::string::npos) << m;
  }
  // The sources are left as they were.
  EXPECT_EQ(read_file(dir / "other.bin"), "FRAME0 frame1 frame2");
  EXPECT_EQ(read_file(dir / "short.bin"), "fra");
  EXPECT_THROW(PartialFile(final_path, point_of("x"), {}), std::runtime_error);  // no source at all
}

TEST(PartialFile, OwnPartialFileOfAnotherRunIsRefused) {
  const TempDir dir("debrisbox_partial");
  const fs::path final_path = dir / "snapshots.bin";
  { PartialFile(final_path).write("frame0 of another run"); }
  EXPECT_THROW(PartialFile(final_path, point_of("frame0 frame1 "), {PartialFile::partial_path(final_path)}),
               std::runtime_error);
  EXPECT_EQ(read_file(PartialFile::partial_path(final_path)), "frame0 of another run");  // not cut
}

TEST(PartialFile, AnEmptyPointStartsAfreshWhateverTheSources) {
  const TempDir dir("debrisbox_partial");
  const fs::path final_path = dir / "snapshots.bin";
  { PartialFile(final_path).write("leftover"); }
  PartialFile f(final_path, ResumePoint{}, {dir / "missing.bin"});
  EXPECT_EQ(read_file(PartialFile::partial_path(final_path)), "");
  f.write("new");
  f.commit();
  EXPECT_EQ(read_file(final_path), "new");
}

}  // namespace
}  // namespace debrisbox
