#pragma once
// Reads one dataset folder (written by vtloc-recorder or YARP's yarpdatadumper) into memory, as
// yarpdataplayer loads it: info.log's type, stamps and source port, then every line of
// data.log. A line that does not parse is skipped and reported with its number and reason; so
// is a last line without its '\n' (the recording was killed mid-write: the dumper ends every
// line with one).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "vtloc/dataset/data_line.h"
#include "vtloc/dataset/info_log.h"

namespace vtloc::dataset {

struct SkippedLine {
  std::size_t line = 0;  // 1-based, in data.log
  std::string reason;
};

struct Dataset {
  std::filesystem::path folder;
  InfoLog info;
  std::vector<DataRecord> records;  // in file order
  std::vector<SkippedLine> skipped;
  bool truncated = false;  // the last line had no '\n' (and is in skipped)
};

/// Throws DatasetError (file and line) for an unreadable or half-written folder: info.log
/// missing or malformed (read_info_log), a type other than Bottle, Image or Depth, data.log
/// missing. An Image or Depth record's message names its file (image_files.h), read when sent.
Dataset load_dataset(const std::filesystem::path& folder);

}  // namespace vtloc::dataset
