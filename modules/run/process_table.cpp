#include "process_table.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "vtloc/ports/run_protocol.h"

namespace vtloc::run_server {
namespace {

// As Run::executeCmd: a program without '/' is tried in the working directory first, then
// (ChildProcess's find_executable) next to vtloc-run and in $PATH.
std::string resolve(const std::string& program, const std::string& workdir) {
  if (program.find('/') != std::string::npos) return program;
  std::error_code ec;
  const std::filesystem::path here =
      (workdir.empty() ? std::filesystem::current_path(ec) : std::filesystem::path(workdir)) /
      program;
  if (std::filesystem::is_regular_file(here, ec) && ::access(here.c_str(), X_OK) == 0)
    return here.string();
  return ports::find_executable(program);
}

}  // namespace

ProcessTable::ProcessTable(std::size_t max) : max_(max) {
  forking_thread_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(jobs_mutex_);
    for (;;) {
      jobs_cv_.wait(lock, [this] { return closing_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // closing
      std::function<void()>* job = jobs_.front();
      lock.unlock();
      (*job)();
      lock.lock();
      jobs_.pop_front();
      jobs_cv_.notify_all();
    }
  });
}

ProcessTable::~ProcessTable() {
  entries_.clear();  // SIGKILL, while the thread that forked them still lives
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    closing_ = true;
  }
  jobs_cv_.notify_all();
  forking_thread_.join();
}

void ProcessTable::on_forking_thread(const std::function<void()>& job) {
  std::function<void()> copy = job;
  std::unique_lock<std::mutex> lock(jobs_mutex_);
  jobs_.push_back(&copy);
  jobs_cv_.notify_all();
  jobs_cv_.wait(lock, [&] { return std::find(jobs_.begin(), jobs_.end(), &copy) == jobs_.end(); });
}

StartResult ProcessTable::start(const std::string& tag, const std::string& command,
                                const std::string& workdir, const std::string& environment) {
  const std::vector<std::string> words = ports::run::split_command(command);
  if (words.empty()) return {-1, "Can't execute command: the command is empty"};
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t alive = 0;
  for (Entry& e : entries_) {
    if (!e.process->running()) continue;
    ++alive;
    if (e.tag == tag) return {-1, "Can't execute command: alias " + tag + " is running already"};
  }
  if (alive >= max_)
    return {-1, "Can't execute command: " + std::to_string(max_) +
                    " processes are running (max_processes)"};
  ports::LaunchSpec spec;
  spec.executable = resolve(words[0], workdir);
  if (spec.executable.empty())  // yarprun's execvp fails with ENOENT and says so
    return {-1, std::string("Can't execute command because ") + std::strerror(ENOENT)};
  spec.args.assign(words.begin() + 1, words.end());
  spec.environment = ports::run::split_environment(environment);
  spec.environment.emplace_back("YARP_IS_YARPRUN", "1");  // as yarprun tells its children
  spec.workdir = workdir;
  std::unique_ptr<ports::ChildProcess> p;
  std::string error;
  on_forking_thread([&] {
    try {
      p = std::make_unique<ports::ChildProcess>(spec);
    } catch (const std::exception& e) {
      error = e.what();
    }
  });
  if (!p) return {-1, "Can't execute command because " + error};
  const long pid = p->pid();
  entries_.push_back(Entry{tag, command, environment, std::move(p)});
  return {pid, ""};
}

bool ProcessTable::signal(const std::string& tag, int sig) {
  std::lock_guard<std::mutex> lock(mutex_);
  bool any = false;
  for (Entry& e : entries_) {
    if (e.tag != tag || !e.process->running()) continue;
    e.process->signal(sig);
    any = true;
  }
  return any;
}

void ProcessTable::signal_all(int sig) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Entry& e : entries_)
    if (e.process->running()) e.process->signal(sig);
}

bool ProcessTable::is_running(const std::string& tag) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Entry& e : entries_)
    if (e.tag == tag && e.process->running()) return true;
  return false;
}

ports::Bottle ProcessTable::ps() {
  std::lock_guard<std::mutex> lock(mutex_);
  ports::Bottle out;
  for (Entry& e : entries_) {
    ports::Bottle& line = out.addList();
    const auto group = [&line](const char* key) -> ports::Bottle& {
      ports::Bottle& g = line.addList();
      g.addString(key);
      return g;
    };
    group("pid").addInt32(static_cast<std::int32_t>(e.process->pid()));
    group("tag").addString(e.tag);
    group("status").addString(e.process->running() ? "running" : "zombie");
    group("cmd").addString(e.command);
    group("env").addString(e.environment);
  }
  return out;
}

std::vector<std::string> ProcessTable::reap() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> lines;
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (it->process->running()) {
      ++it;
      continue;
    }
    lines.push_back(it->tag + " (pid " + std::to_string(it->process->pid()) +
                    ") ended: " + it->process->describe());
    it = entries_.erase(it);
  }
  return lines;
}

std::size_t ProcessTable::running() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::size_t n = 0;
  for (Entry& e : entries_) n += e.process->running() ? 1 : 0;
  return n;
}

}  // namespace vtloc::run_server
