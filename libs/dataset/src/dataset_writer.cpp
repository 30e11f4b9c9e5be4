#include "vtloc/dataset/dataset_writer.h"

#include <stdexcept>

#include "vtloc/dataset/data_line.h"
#include "vtloc/dataset/info_log.h"

namespace vtloc::dataset {

namespace {
void open_or_throw(std::ofstream& f, const std::filesystem::path& path) {
  f.open(path, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!f) throw std::runtime_error(path.string() + ": cannot be written");
}
}  // namespace

DatasetWriter::DatasetWriter(std::filesystem::path folder, const std::string& type,
                             StampHeader header)
    : folder_(std::move(folder)) {
  std::error_code ec;
  std::filesystem::create_directories(folder_, ec);
  if (ec) throw std::runtime_error(folder_.string() + ": cannot be created: " + ec.message());
  open_or_throw(info_, folder_ / "info.log");
  open_or_throw(data_, folder_ / "data.log");
  info_ << info_header(type, header);
  info_.flush();
  if (!info_) throw std::runtime_error((folder_ / "info.log").string() + ": write failed");
}

void DatasetWriter::connection(double time, const std::string& source, bool connected) {
  info_ << info_connection_line(time, source, connected);
  info_.flush();
}

void DatasetWriter::record(const LineStamps& stamps, std::string_view message_text) {
  const std::string line = format_data_line(stamps, message_text);
  data_.write(line.data(), static_cast<std::streamsize>(line.size()));
  ++records_;
  bytes_ += line.size();
}

void DatasetWriter::flush() {
  data_.flush();
  if (!data_) throw std::runtime_error((folder_ / "data.log").string() + ": write failed");
  if (!info_) throw std::runtime_error((folder_ / "info.log").string() + ": write failed");
}

}  // namespace vtloc::dataset
