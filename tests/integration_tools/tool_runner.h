#pragma once
// Runs a vtloc executable from <build>/bin to completion, capturing stdout, stderr and how it
// ended (exit code or signal), plus a per-test scratch directory.
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/child_process.h"

namespace vtloc::test {

struct ToolResult {
  int exit_code = -1;  // valid when !signaled
  bool signaled = false;
  int signal = 0;
  std::string out, err;

  bool exited_with(int code) const { return !signaled && exit_code == code; }
  // Non-empty lines of stderr.
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string l; std::getline(in, l);)
      if (!l.empty()) lines.push_back(l);
    return lines;
  }
};

inline std::filesystem::path build_dir() {
  const char* b = std::getenv("VTLOC_BUILD_DIR");
  return b ? std::filesystem::path(b) : std::filesystem::current_path();
}
inline std::filesystem::path tool_path(const std::string& name) {
  return build_dir() / "bin" / name;
}

// A fresh directory under the system temp dir, removed by the destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("vtloc-tools-" + std::to_string(::getpid()) + "-" + tag);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
  }

 private:
  std::filesystem::path path_;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs tool `name` with `args` (stdin from /dev/null), waiting for it to end; after
// `timeout_s` it is killed (SIGKILL, reported as signaled) so that a hanging tool fails the test.
inline ToolResult run_tool(const std::string& name, const std::vector<std::string>& args,
                           const std::filesystem::path& scratch, double timeout_s = 120.0) {
  const auto out_path = scratch / (name + ".stdout");
  const auto err_path = scratch / (name + ".stderr");
  std::vector<std::string> argv{tool_path(name).string()};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildOptions options;
  options.stdout_path = out_path.string();
  options.stderr_path = err_path.string();
  options.pipe_stdin = false;
  ChildProcess child(argv, options);
  if (child.wait(static_cast<int>(timeout_s * 1000.0)) == -1) {
    child.signal(SIGKILL);
    child.wait();
  }
  ToolResult r;
  r.signaled = child.signaled();
  r.signal = child.term_signal();
  r.exit_code = child.exit_code();
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

}  // namespace vtloc::test
