#include "io/states/snapshot_archive.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/atomic_file.h"

namespace debrisbox {
namespace {
namespace fs = std::filesystem;

class SnapshotArchiveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("debrisbox_archive_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static FrameSnapshot frame(double t) {
    FrameSnapshot s;
    s.time = t;
    s.disks.push_back({100.25 + t, -3.5, 0.31, 12.5 * t, -0.75, 0});
    s.disks.push_back({812.3310497, 40.0, 1.0, 61.13173, 2.0, 3});
    s.segments.push_back({0, 0, 10, 0});
    s.segments.push_back({10, 0, 10, 5, t > 0 ? 2.5e6 : 0.0, -1.25e5});
    s.segments.push_back({10, 5, 20, 5});
    return s;
  }

  fs::path dir_;
};

TEST_F(SnapshotArchiveTest, FramesComeBackInOrderToSinglePrecision) {
  const fs::path path = dir_ / "snapshots.bin";
  {
    SnapshotArchiveWriter w(path, "debrisbox test scene");
    for (int i = 0; i < 3; ++i) w.append(frame(0.05 * i));
    EXPECT_FALSE(fs::exists(path));  // only a temporary file until commit
    w.commit();
    EXPECT_EQ(w.frames(), 3);
  }
  SnapshotArchiveReader r(path);
  EXPECT_EQ(r.provenance(), "debrisbox test scene");
  for (int i = 0; i < 3; ++i) {
    const auto got = r.next();
    ASSERT_TRUE(got) << i;
    const FrameSnapshot want = frame(0.05 * i);
    EXPECT_EQ(got->time, want.time);  // times stay double
    ASSERT_EQ(got->disks.size(), want.disks.size());
    for (std::size_t k = 0; k < want.disks.size(); ++k) {
      const FrameDisk &a = got->disks[k], &b = want.disks[k];
      // float keeps 24 bits: a relative error below 6e-8 (0.05 mm at 812 m).
      for (auto [x, y] : {std::pair{a.x, b.x}, {a.y, b.y}, {a.r, b.r}, {a.vx, b.vx}, {a.vy, b.vy}}) {
        EXPECT_NEAR(x, y, 6e-8 * std::abs(y)) << i << " " << k;
      }
      EXPECT_EQ(a.radius_class, b.radius_class);
    }
    ASSERT_EQ(got->segments.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(got->segments[k].ax, want.segments[k].ax);  // geometry stays double
      EXPECT_EQ(got->segments[k].by, want.segments[k].by);
      EXPECT_NEAR(got->segments[k].fx, want.segments[k].fx, 6e-8 * std::abs(want.segments[k].fx));
      EXPECT_NEAR(got->segments[k].fy, want.segments[k].fy, 6e-8 * std::abs(want.segments[k].fy));
    }
  }
  EXPECT_FALSE(r.next());
  EXPECT_FALSE(r.next());
}

// A writer abandoned (a killed or failed run) leaves no snapshots.bin, only its hidden partial file, which a
// resumed run continues.
TEST_F(SnapshotArchiveTest, AbandonedWriterLeavesOnlyItsPartialFile) {
  {
    SnapshotArchiveWriter w(dir_ / "snapshots.bin", "p");
    w.append(frame(0));
  }
  EXPECT_FALSE(fs::exists(dir_ / "snapshots.bin"));
  EXPECT_TRUE(fs::exists(dir_ / ".snapshots.bin.partial"));
}

// What a checkpoint records is enough to continue the file: from the killed run's partial file (what was
// appended after the point is cut) or from a finished file's first bytes; the result is the file an
// uninterrupted writer makes.
TEST_F(SnapshotArchiveTest, ContinuesFromARecordedPoint) {
  const fs::path whole = dir_ / "whole" / "snapshots.bin";
  {
    SnapshotArchiveWriter w(whole, "p");
    for (int i = 0; i < 4; ++i) w.append(frame(0.05 * i));
    w.commit();
  }
  const fs::path path = dir_ / "snapshots.bin";
  SnapshotArchivePoint point;
  {
    SnapshotArchiveWriter w(path, "p");
    for (int i = 0; i < 2; ++i) w.append(frame(0.05 * i));
    point = w.sync();
    w.append(frame(0.05 * 2));  // after the checkpoint: must be cut
  }
  EXPECT_EQ(point.frames, 2);
  {
    SnapshotArchiveWriter w(path, "p", point, {PartialFile::partial_path(path)});
    for (int i = 2; i < 4; ++i) w.append(frame(0.05 * i));
    w.commit();
  }
  EXPECT_EQ(read_file(path), read_file(whole));
  // From the finished file of another folder (a run resumed elsewhere): the same bytes again.
  const fs::path elsewhere = dir_ / "elsewhere" / "snapshots.bin";
  {
    SnapshotArchiveWriter w(elsewhere, "p", point, {PartialFile::partial_path(elsewhere), whole});
    for (int i = 2; i < 4; ++i) w.append(frame(0.05 * i));
    w.commit();
  }
  EXPECT_EQ(read_file(elsewhere), read_file(whole));
}

TEST_F(SnapshotArchiveTest, ContinuingFromAnotherRunsFileIsRefused) {
  const fs::path other = dir_ / "other" / "snapshots.bin";
  {
    SnapshotArchiveWriter w(other, "another scene");
    for (int i = 0; i < 3; ++i) w.append(frame(0.05 * i));
    w.commit();
  }
  SnapshotArchivePoint point;
  {
    SnapshotArchiveWriter w(dir_ / "snapshots.bin", "p");
    w.append(frame(0));
    point = w.sync();
  }
  fs::remove(PartialFile::partial_path(dir_ / "snapshots.bin"));
  try {
    SnapshotArchiveWriter w(dir_ / "snapshots.bin", "p", point, {PartialFile::partial_path(dir_ / "snapshots.bin"), other});
    FAIL() << "continued from another run's file";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(".snapshots.bin.partial: missing"), std::string::npos) << what;
    EXPECT_NE(what.find("not the ones the checkpoint saw"), std::string::npos) << what;
  }
}

TEST_F(SnapshotArchiveTest, OtherWallsInALaterFrameAreRefused) {
  SnapshotArchiveWriter w(dir_ / "snapshots.bin", "p");
  w.append(frame(0));
  FrameSnapshot other = frame(0.05);
  other.segments.pop_back();
  EXPECT_THROW(w.append(other), std::runtime_error);
}

TEST_F(SnapshotArchiveTest, DamagedFilesAreClearErrors) {
  const fs::path path = dir_ / "snapshots.bin";
  {
    SnapshotArchiveWriter w(path, "p");
    w.append(frame(0));
    w.append(frame(0.05));
    w.commit();
  }
  const std::string whole = read_file(path);
  auto message = [&](const std::string& bytes) {
    write_file_atomically(dir_ / "bad.bin", bytes);
    try {
      SnapshotArchiveReader r(dir_ / "bad.bin");
      while (r.next()) {
      }
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Cut inside the second frame, and just before the end record: both name the file.
  const std::string cut = message(whole.substr(0, whole.size() - 30));
  EXPECT_NE(cut.find("bad.bin"), std::string::npos) << cut;
  const std::string no_end = message(whole.substr(0, whole.size() - 9));
  EXPECT_NE(no_end.find("cut short after 2 frames"), std::string::npos) << no_end;
  // Not a snapshots file at all.
  const std::string other = message("a file of something else entirely");
  EXPECT_NE(other.find("bad.bin"), std::string::npos) << other;
}

}  // namespace
}  // namespace debrisbox
