#pragma once
// Test helper shared by the multi-process tests: a child started with posix_spawn, stdout read
// line by line through a pipe with a timeout (a hang guard) or sent to a file, stdin a pipe or
// /dev/null, stderr inherited or sent to a file, extra environment variables; the destructor
// kills it if it is still running.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace vtloc::test {

struct ChildOptions {
  std::map<std::string, std::string> env;  ///< added to (or replacing in) the parent's environment
  std::string stdout_path;                 ///< empty: a pipe read with read_line()
  std::string stderr_path;                 ///< empty: inherit the parent's stderr
  bool pipe_stdin = true;                  ///< false: stdin is /dev/null
};

class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& argv, const ChildOptions& options = {}) {
    if (argv.empty()) throw std::invalid_argument("ChildProcess: empty argv");
    int in[2] = {-1, -1}, out[2];
    if (::pipe2(out, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    if (options.pipe_stdin && ::pipe2(in, O_CLOEXEC) != 0) {
      ::close(out[0]);
      ::close(out[1]);
      throw std::runtime_error("pipe failed");
    }
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    if (options.pipe_stdin)
      posix_spawn_file_actions_adddup2(&fa, in[0], 0);
    else
      posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    if (options.stdout_path.empty())
      posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    else
      posix_spawn_file_actions_addopen(&fa, 1, options.stdout_path.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (!options.stderr_path.empty())
      posix_spawn_file_actions_addopen(&fa, 2, options.stderr_path.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
    std::vector<std::string> envs;
    for (char** e = environ; *e; ++e) {
      const std::string kv = *e;
      if (!options.env.count(kv.substr(0, kv.find('=')))) envs.push_back(kv);
    }
    for (const auto& [k, v] : options.env) envs.push_back(k + "=" + v);
    std::vector<char*> cargv, cenv;
    for (const auto& s : argv) cargv.push_back(const_cast<char*>(s.c_str()));
    cargv.push_back(nullptr);
    for (auto& s : envs) cenv.push_back(s.data());
    cenv.push_back(nullptr);
    const int rc = ::posix_spawn(&pid_, argv[0].c_str(), &fa, nullptr, cargv.data(), cenv.data());
    posix_spawn_file_actions_destroy(&fa);
    if (options.pipe_stdin) {
      ::close(in[0]);
      stdin_ = in[1];
    }
    ::close(out[1]);
    stdout_ = out[0];
    if (rc != 0) {
      pid_ = -1;
      throw std::runtime_error("cannot start " + argv[0]);
    }
  }
  ~ChildProcess() {
    if (stdin_ >= 0) ::close(stdin_);
    if (stdout_ >= 0) ::close(stdout_);
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  void write(const std::string& s) {
    if (stdin_ < 0) throw std::logic_error("child's stdin is not a pipe (or already closed)");
    std::size_t off = 0;
    while (off < s.size()) {
      const ssize_t n = ::write(stdin_, s.data() + off, s.size() - off);
      if (n <= 0) throw std::runtime_error("write to child failed");
      off += static_cast<std::size_t>(n);
    }
  }
  void close_stdin() {
    if (stdin_ >= 0) ::close(stdin_);
    stdin_ = -1;
  }
  /// The next stdout line; "" on EOF or when nothing came within `timeout_ms`.
  std::string read_line(int timeout_ms = 20000) {
    for (;;) {
      if (auto nl = buf_.find('\n'); nl != std::string::npos) {
        std::string line = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        return line;
      }
      pollfd p{stdout_, POLLIN, 0};
      if (::poll(&p, 1, timeout_ms) <= 0) return {};
      char tmp[4096];
      const ssize_t n = ::read(stdout_, tmp, sizeof tmp);
      if (n <= 0) return {};
      buf_.append(tmp, static_cast<std::size_t>(n));
    }
  }
  void signal(int sig) {
    if (pid_ > 0 && !waited_) ::kill(pid_, sig);
  }
  /// Waits for the exit (at most `timeout_ms`, or forever if negative); returns the exit code,
  /// 128 + signal, or -1 if it is still running (then it is left to the destructor).
  int wait(int timeout_ms = -1) {
    for (int waited = 0; timeout_ms < 0 || waited <= timeout_ms; waited += 10) {
      int st = 0;
      const pid_t r = ::waitpid(pid_, &st, timeout_ms < 0 ? 0 : WNOHANG);
      if (r == pid_) {
        waited_ = true;
        status_ = st;
        return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
      }
      if (r < 0) return -1;
      ::usleep(10000);
    }
    return -1;
  }
  pid_t pid() const { return pid_; }
  /// After a successful wait(): whether a signal ended it, and which.
  bool signaled() const { return waited_ && WIFSIGNALED(status_); }
  int term_signal() const { return signaled() ? WTERMSIG(status_) : 0; }
  /// After a successful wait(): the exit code, or -1 if a signal ended it.
  int exit_code() const { return waited_ && WIFEXITED(status_) ? WEXITSTATUS(status_) : -1; }

 private:
  pid_t pid_ = -1;
  int stdin_ = -1, stdout_ = -1;
  bool waited_ = false;
  int status_ = 0;
  std::string buf_;
};

}  // namespace vtloc::test
