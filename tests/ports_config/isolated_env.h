#pragma once
// Test helper: points every ResourceFinder root at subdirectories of `root` so the host's
// files never take part, enters root/cwd, and restores the working directory at the end.
//   root/userconf  $YARP_CONFIG_HOME        root/user      $YARP_DATA_HOME
//   root/etc       $YARP_CONFIG_DIRS        root/inst1:root/inst2  $YARP_DATA_DIRS
//   root/project   $VTLOC_CONF_DIR          YARP_ROBOT_NAME unset

#include <stdlib.h>

#include <filesystem>

class IsolatedEnv {
 public:
  explicit IsolatedEnv(const std::filesystem::path& root) : cwd_(std::filesystem::current_path()) {
    ::setenv("YARP_DATA_HOME", (root / "user").c_str(), 1);
    ::setenv("YARP_CONFIG_HOME", (root / "userconf").c_str(), 1);
    ::setenv("YARP_CONFIG_DIRS", (root / "etc").c_str(), 1);
    ::setenv("YARP_DATA_DIRS",
             ((root / "inst1").string() + ":" + (root / "inst2").string()).c_str(), 1);
    ::setenv("VTLOC_CONF_DIR", (root / "project").c_str(), 1);
    ::unsetenv("YARP_ROBOT_NAME");
    std::filesystem::create_directories(root / "cwd");
    std::filesystem::current_path(root / "cwd");
  }
  ~IsolatedEnv() {
    std::filesystem::current_path(cwd_);
    ::unsetenv("YARP_ROBOT_NAME");
  }
  IsolatedEnv(const IsolatedEnv&) = delete;
  IsolatedEnv& operator=(const IsolatedEnv&) = delete;

 private:
  std::filesystem::path cwd_;
};
