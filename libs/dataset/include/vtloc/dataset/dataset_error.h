#pragma once
// A dataset that cannot be read: the file, the line (0: the file as a whole) and the problem,
// formatted "<file>:<line>: <problem>" (or "<file>: <problem>").
#include <filesystem>
#include <stdexcept>
#include <string>

namespace vtloc::dataset {

class DatasetError : public std::runtime_error {
 public:
  DatasetError(std::filesystem::path file, std::size_t line, const std::string& problem);
  const std::filesystem::path& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::filesystem::path file_;
  std::size_t line_;
};

}  // namespace vtloc::dataset
