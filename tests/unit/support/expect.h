// Checks the unit tests share: a text containing a part, the SceneError a call throws, what a call prints on
// stdout or stderr, and small files written and read back.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "common/scene_error.h"

namespace debrisbox::test_support {

inline ::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\"\n    does not contain \"" << part << "\"";
}

// The SceneError `call` throws, or a test failure (and an error naming none).
template <class Call>
SceneError scene_error_of(Call&& call) {
  try {
    std::forward<Call>(call)();
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError, none was thrown";
  return SceneError("", "<no error>", "", "");
}

// What `call` printed on stdout (printf and std::cout alike), and its result in `result`.
template <class Result, class Call>
std::string stdout_of(Result& result, Call&& call) {
  ::testing::internal::CaptureStdout();
  result = std::forward<Call>(call)();
  return ::testing::internal::GetCapturedStdout();
}

template <class Result, class Call>
std::string stderr_of(Result& result, Call&& call) {
  ::testing::internal::CaptureStderr();
  result = std::forward<Call>(call)();
  return ::testing::internal::GetCapturedStderr();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace debrisbox::test_support

#define EXPECT_CONTAINS(text, part) EXPECT_TRUE(::debrisbox::test_support::contains((text), (part)))
