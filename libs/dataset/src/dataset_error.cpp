#include "vtloc/dataset/dataset_error.h"

namespace vtloc::dataset {

namespace {
std::string located(const std::filesystem::path& file, std::size_t line,
                    const std::string& problem) {
  std::string out = file.string();
  if (line > 0) {
    out.push_back(':');
    out.append(std::to_string(line));
  }
  out.append(": ").append(problem);
  return out;
}
}  // namespace

DatasetError::DatasetError(std::filesystem::path file, std::size_t line, const std::string& problem)
    : std::runtime_error(located(file, line, problem)), file_(std::move(file)), line_(line) {}

}  // namespace vtloc::dataset
