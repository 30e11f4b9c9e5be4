#include "vtloc/dataset/dataset_reader.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "vtloc/dataset/dataset_error.h"
#include "vtloc/dataset/image_files.h"

namespace vtloc::dataset {

Dataset load_dataset(const std::filesystem::path& folder) {
  Dataset d;
  d.folder = folder;
  d.info = read_info_log(folder / "info.log");
  if (d.info.type != kBottleType && d.info.type != kImageType && d.info.type != kDepthType)
    throw DatasetError(folder / "info.log", 1,
                       "type \"" + d.info.type +
                           "\" is not replayed (Bottle, Image with ppm/pgm files, Depth)");
  const std::filesystem::path data_file = folder / "data.log";
  std::ifstream in(data_file, std::ios::binary);
  if (!in) throw DatasetError(data_file, 0, "cannot be opened");
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  if (in.bad()) throw DatasetError(data_file, 0, "read failed");
  const std::size_t columns = stamp_columns(d.info.stamp);
  std::size_t start = 0;
  for (std::size_t number = 1; start < text.size(); ++number) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      d.truncated = true;
      d.skipped.push_back({number,
                           "truncated last line (no newline: the recording was cut "
                           "mid-write)"});
      break;
    }
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    try {
      DataRecord r = parse_data_line(line, columns);
      r.line = number;
      d.records.push_back(std::move(r));
    } catch (const std::invalid_argument& e) {
      d.skipped.push_back({number, e.what()});
    }
  }
  return d;
}

}  // namespace vtloc::dataset
