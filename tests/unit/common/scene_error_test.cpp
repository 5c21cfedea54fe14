// The one error type for bad input (src/common/scene_error.h): its parts, and the message a user reads, with "<scene>"
// and "/" standing in for a file or a path that is not known.
#include "common/scene_error.h"

#include <gtest/gtest.h>

#include <string>

namespace debrisbox {
namespace {

TEST(SceneError, TheMessageNamesTheFileThePathWhatWasExpectedAndWhatWasFound) {
  const SceneError e("box.json", "/time/dt", "a number > 0 (s)", "-1");
  EXPECT_EQ(std::string(e.what()), "box.json: /time/dt: expected a number > 0 (s), found -1");
  EXPECT_EQ(e.file(), "box.json");
  EXPECT_EQ(e.json_path(), "/time/dt");
  EXPECT_EQ(e.expected(), "a number > 0 (s)");
  EXPECT_EQ(e.found(), "-1");
}

TEST(SceneError, AnUnknownFileOrPathIsSaidSo) {
  EXPECT_EQ(std::string(SceneError("", "--set", "/json/pointer=value", "\"x\"").what()),
            "<scene>: --set: expected /json/pointer=value, found \"x\"");
  EXPECT_EQ(std::string(SceneError("box.json", "", "valid JSON", "end of input").what()),
            "box.json: /: expected valid JSON, found end of input") << "the document's root";
}

}  // namespace
}  // namespace debrisbox
