// The one error type for bad input. Carries what a user needs to fix the scene:
// the file, the JSON path, what was expected and what was found. main() maps it to exit status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace debrisbox {

class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, std::string json_path, std::string expected, std::string found)
      : std::runtime_error(format(file, json_path, expected, found)),
        file_(std::move(file)),
        json_path_(std::move(json_path)),
        expected_(std::move(expected)),
        found_(std::move(found)) {}

  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

 private:
  static std::string format(const std::string& file, const std::string& path,
                            const std::string& expected, const std::string& found) {
    std::string where = file.empty() ? std::string("<scene>") : file;
    std::string at = path.empty() ? std::string("/") : path;
    return where + ": " + at + ": expected " + expected + ", found " + found;
  }
  std::string file_, json_path_, expected_, found_;
};

}  // namespace debrisbox
