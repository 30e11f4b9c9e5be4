#pragma once
// Writes one dataset folder as yarpdatadumper does: info.log (header, then a line per connection
// change) and data.log (a line per message, data_line.h). Not thread-safe: one owner, or a lock.
// Lines go through the streams' buffers; flush() pushes them to the files (info.log lines are
// flushed at once: they are rare, and a reader needs the source line early).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "vtloc/dataset/stamp_policy.h"

namespace vtloc::dataset {

class DatasetWriter {
 public:
  /// Creates `folder` (and its parents) and starts info.log and data.log, replacing files of
  /// those names. Throws std::runtime_error naming the file that cannot be written.
  DatasetWriter(std::filesystem::path folder, const std::string& type, StampHeader header);

  void connection(double time, const std::string& source, bool connected);
  /// One message: its stamps and its text (a Bottle's toString()).
  void record(const LineStamps& stamps, std::string_view message_text);
  /// Throws std::runtime_error when a write failed since the last flush (disk full, ...).
  void flush();

  const std::filesystem::path& folder() const { return folder_; }
  std::uint64_t records() const { return records_; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  std::filesystem::path folder_;
  std::ofstream info_;
  std::ofstream data_;
  std::uint64_t records_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace vtloc::dataset
