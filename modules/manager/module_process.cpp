#include "module_process.h"

#include <signal.h>

#include <stdexcept>

#include "app_runner.h"

namespace vtloc::manager {

NodeProcess::NodeProcess(const std::string& node, std::string tag, const std::string& command,
                         const std::string& workdir, const std::string& environment)
    : client_(node), tag_(std::move(tag)) {
  const ports::run::StartReply r = client_.start(tag_, command, workdir, environment);
  if (r.pid <= 0) {
    std::string text = r.text;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    for (char& c : text)
      if (c == '\n') c = ' ';
    throw std::runtime_error(client_.node() + " did not start it: " + text);
  }
  pid_ = r.pid;
}

std::optional<int> NodeProcess::poll() {
  if (status_) return status_;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_check_) return std::nullopt;  // at most two questions a second
  next_check_ = now + std::chrono::milliseconds(500);
  try {
    const bool running = client_.is_running(tag_);
    unreachable_since_.reset();
    if (!running) {
      status_ = 0;
      ended_how_ = "ended on " + client_.node();
    }
  } catch (const std::exception& e) {
    if (!unreachable_since_) unreachable_since_ = now;
    if (now - *unreachable_since_ >= std::chrono::seconds(3)) {
      status_ = 1;
      ended_how_ = "lost: " + std::string(e.what());
    }
  }
  return status_;
}

void NodeProcess::signal(int sig) {
  try {
    const bool ok = sig == SIGTERM ? client_.sigterm(tag_) : client_.kill(tag_, sig);
    if (!ok) note(client_.node() + " could not signal " + tag_ + " (it may have ended)");
  } catch (const std::exception& e) {
    note("cannot signal " + tag_ + ": " + e.what());
  }
}

}  // namespace vtloc::manager
