#pragma once
// The one exception type of the configuration layer (.ini files, command line, application XML).
// what() is a complete one-line message: "<file>:<line>: <problem>" (line omitted when unknown).

#include <stdexcept>
#include <string>

namespace vtloc::ports {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, const std::string& problem)
      : std::runtime_error(format(file, line, problem)), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }  // 0 when not tied to a line

 private:
  static std::string format(const std::string& file, int line, const std::string& problem);

  std::string file_;
  int line_;
};

}  // namespace vtloc::ports
