#include "vtloc/ports/private_name_server.h"

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace vtloc::ports {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void stop_child(ChildProcess& p, std::chrono::milliseconds grace) {
  if (!p.running()) return;
  p.signal(SIGTERM);
  const auto end = Clock::now() + grace;
  while (p.running() && Clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (p.running()) p.signal(SIGKILL);
  while (p.running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

PrivateNameServer::PrivateNameServer(const fs::path& config_home)
    : home_(fs::absolute(config_home)) {
  fs::remove_all(home_);
  fs::create_directories(home_);
  ::setenv("YARP_CONFIG_HOME", home_.c_str(), 1);
  ::unsetenv("YARP_NAMESPACE");
  LaunchSpec spec;
  spec.executable = find_executable("vtloc-server");
  if (spec.executable.empty())
    throw std::runtime_error("vtloc-server not found next to this program nor in $PATH");
  spec.args = {"--ip", "127.0.0.1", "--socket", "0", "--write"};
  spec.environment = environment();
  spec.output_file = (home_ / "vtloc-server.log").string();
  server_ = std::make_unique<ChildProcess>(spec);
  const fs::path conf = home_ / "yarp.conf";
  for (int i = 0; i < 400; ++i) {
    if (const auto a = read_name_server_file(conf)) {
      address_ = *a;
      return;
    }
    if (!server_->running()) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
  }
  stop_child(*server_, std::chrono::seconds(5));
  throw std::runtime_error("the private vtloc-server did not start (see " + spec.output_file + ")");
}

PrivateNameServer::~PrivateNameServer() {
  if (server_) stop_child(*server_, std::chrono::seconds(5));
}

std::vector<std::pair<std::string, std::string>> PrivateNameServer::environment() const {
  return {{"YARP_CONFIG_HOME", home_.string()}};
}

}  // namespace vtloc::ports
