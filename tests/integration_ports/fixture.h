#pragma once
// A private YARP environment per test: temp YARP_CONFIG_HOME, a vtloc-server on an
// OS-chosen port (found from its --json line), and helpers to start vtloc processes.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "../support/child_process.h"
#include "../support/timeout_scale.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/port_core.h"

namespace vtloc::test {

/// A file's whole text ("" when it cannot be read).
inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Where the build put vtloc's programs ($VTLOC_BUILD_DIR/bin).
inline std::filesystem::path build_bin_dir() {
  const char* b = std::getenv("VTLOC_BUILD_DIR");
  return std::filesystem::path(b ? b : ".") / "bin";
}

/// An empty temporary directory named after `prefix`, this process and the running test.
inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / (prefix + std::to_string(::getpid()) + "-" +
                                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

class YarpEnv : public ::testing::Test {
 protected:
  void SetUp() override {
    bin_ = build_bin_dir();
    home_ = fresh_test_dir("vtloc-it-");
    ::setenv("YARP_CONFIG_HOME", home_.c_str(), 1);
    ::unsetenv("YARP_NAMESPACE");
    server_ = start({"vtloc-server", "--socket", "0", "--write", "--json"});
    auto j = nlohmann::json::parse(server_->read_line());
    addr_ = {j["host"], j["port"].get<int>(), "yarp"};
  }
  void TearDown() override {
    server_->signal(SIGTERM);
    server_->wait();
    std::filesystem::remove_all(home_);
  }
  std::unique_ptr<ChildProcess> start(std::vector<std::string> argv,
                                      const std::map<std::string, std::string>& extra_env = {}) {
    argv[0] = (bin_ / argv[0]).string();
    ChildOptions options;
    options.env = {{"YARP_CONFIG_HOME", home_.string()}, {"VTLOC_PORTS_LOG", "warn"}};
    for (const auto& [k, v] : extra_env) options.env[k] = v;
    return std::make_unique<ChildProcess>(argv, options);
  }
  // Waits (bounded) until `name` is registered: 30 s, scaled (an instrumented localizer builds
  // its grid in 12-31 s on an idle machine, and more when the machine is shared).
  bool wait_registered(const std::string& name) {
    ports::NameClient nc(addr_);
    for (int i = 0; i < test::scaled_attempts(1200); ++i) {
      if (nc.query(name)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }
  bool wait_unregistered(const std::string& name) {
    ports::NameClient nc(addr_);
    for (int i = 0; i < test::scaled_attempts(400); ++i) {
      if (!nc.query(name)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    return false;
  }
  ports::PortOptions port_options() const {
    ports::PortOptions o;
    o.name_server = addr_;
    return o;
  }

  std::filesystem::path bin_, home_;
  std::unique_ptr<ChildProcess> server_;
  ports::NameServerAddress addr_;
};

}  // namespace vtloc::test
