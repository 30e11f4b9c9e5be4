#pragma once
// Shared helpers of the geometry unit tests (temp files, data meshes).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace vtloc::geometry::test {

inline std::string data_mesh(const std::string& name) {
  const char* dir = std::getenv("VTLOC_DATA_DIR");
  return std::string(dir ? dir : "data") + "/meshes/" + name;
}

/// A per-test temporary directory removed at destruction.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("vtloc-geo-" + std::to_string(rd()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name, const std::string& content) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << content;
    return p;
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace vtloc::geometry::test
