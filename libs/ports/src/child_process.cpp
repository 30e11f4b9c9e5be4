#include "vtloc/ports/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

extern char** environ;

namespace vtloc::ports {

namespace {

bool is_executable(const std::filesystem::path& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

std::string find_executable(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return name;
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto sibling = self.parent_path() / name;
    if (is_executable(sibling)) return sibling.string();
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = dirs.substr(start, end - start);
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (is_executable(candidate)) return candidate.string();
    start = end + 1;
  }
  return "";
}

ChildProcess::ChildProcess(const LaunchSpec& spec) {
  // Everything the child needs is prepared before fork (only async-signal-safe calls after).
  std::map<std::string, std::string> extra;
  std::vector<std::string> env;
  for (const auto& [k, v] : spec.environment) extra[k] = v;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string kv = *e;
    if (extra.count(kv.substr(0, kv.find('='))) == 0) env.push_back(kv);
  }
  for (const auto& [k, v] : extra) env.push_back(k + "=" + v);
  std::vector<std::string> argv_s = {spec.executable};
  argv_s.insert(argv_s.end(), spec.args.begin(), spec.args.end());
  std::vector<char*> argv, envp;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  for (auto& s : env) envp.push_back(s.data());
  envp.push_back(nullptr);

  int output = -1;
  if (!spec.output_file.empty()) {
    output = ::open(spec.output_file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (output < 0)
      throw std::runtime_error("cannot open '" + spec.output_file + "': " + std::strerror(errno));
  }
  struct CloseOutput {
    int fd;
    ~CloseOutput() {
      if (fd >= 0) ::close(fd);
    }
  } close_output{output};
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0)
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t launcher = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) {
    const int err = errno;
    ::close(report[0]);
    ::close(report[1]);
    throw std::runtime_error(std::string("fork: ") + std::strerror(err));
  }
  if (pid_ == 0) {
    ::close(report[0]);
    ::setpgid(0, 0);
    // A launcher that dies without stopping its children (SIGKILL, crash) still stops them.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != launcher) ::_exit(127);
    // The launcher's signal dispositions must not leak into the child.
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGPIPE, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (output >= 0) {  // dup2 clears close-on-exec on the copies
      ::dup2(output, STDOUT_FILENO);
      ::dup2(output, STDERR_FILENO);
    }
    int stage = 0;  // 0 chdir, 1 exec
    if (!spec.workdir.empty() && ::chdir(spec.workdir.c_str()) != 0) {
    } else {
      stage = 1;
      ::execve(argv[0], argv.data(), envp.data());
    }
    const int msg[2] = {stage, errno};
    [[maybe_unused]] ssize_t n = ::write(report[1], msg, sizeof msg);
    ::_exit(127);
  }
  ::setpgid(pid_, pid_);  // also from the parent: no race with an early signal()
  ::close(report[1]);
  int msg[2] = {0, 0};
  ssize_t n;
  do {
    n = ::read(report[0], msg, sizeof msg);
  } while (n < 0 && errno == EINTR);
  ::close(report[0]);
  if (n == static_cast<ssize_t>(sizeof msg)) {
    ::waitpid(pid_, nullptr, 0);
    pid_ = -1;
    throw std::runtime_error(
        msg[0] == 0 ? "cannot enter workdir '" + spec.workdir + "': " + std::strerror(msg[1])
                    : "cannot execute '" + spec.executable + "': " + std::strerror(msg[1]));
  }
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) {
    ::kill(-pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
}

std::optional<int> ChildProcess::poll() {
  if (status_ || pid_ <= 0) return status_;
  int st = 0;
  const pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == pid_) {
    raw_status_ = st;
    status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  }
  return status_;
}

void ChildProcess::signal(int sig) {
  if (pid_ > 0 && !poll()) ::kill(-pid_, sig);
}

std::string ChildProcess::describe() const {
  if (!status_) return "running";
  if (WIFSIGNALED(raw_status_)) return "killed by signal " + std::to_string(WTERMSIG(raw_status_));
  return "exit " + std::to_string(WEXITSTATUS(raw_status_));
}

}  // namespace vtloc::ports
