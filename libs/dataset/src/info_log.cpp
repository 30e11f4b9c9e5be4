#include "vtloc/dataset/info_log.h"

#include <fstream>
#include <sstream>
#include <vector>

#include "vtloc/dataset/data_line.h"
#include "vtloc/dataset/dataset_error.h"

namespace vtloc::dataset {

namespace {

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

std::string info_header(const std::string& type, StampHeader header) {
  std::string text = "Type: ";
  text.append(type).append(";\nStamp: ").append(stamp_header_name(header)).append(";\n");
  return text;
}

std::string info_connection_line(double time, const std::string& source, bool connected) {
  // Appended, not "[" + ...: GCC 12 at -O3 reports a false -Wrestrict on `"lit" + string`.
  std::string line(1, '[');
  line.append(format_stamp(time)).append("] ").append(source);
  line.append(connected ? " [connected]\n" : " [disconnected]\n");
  return line;
}

InfoLog read_info_log(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw DatasetError(file, 0, "cannot be opened");
  InfoLog info;
  std::string line;
  std::size_t number = 0;
  bool have_type = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::vector<std::string> w = words(line);
    if (!have_type) {
      if (w.size() < 2 || w[0] != "Type:" || w[1].size() < 2 || w[1].back() != ';')
        throw DatasetError(
            file, number,
            "expected \"Type: <type>;\" (e.g. \"Type: Bottle;\"), got \"" + line + "\"");
      info.type = w[1].substr(0, w[1].size() - 1);
      have_type = true;
      continue;
    }
    if (w.empty()) continue;
    if (w[0].find("Stamp") != std::string::npos) {
      const std::string value = w.size() >= 2 ? w[1] : "";
      if (value == "rx;") {
        info.stamp = StampHeader::rx;
      } else if (value == "tx;") {
        info.stamp = StampHeader::tx;
      } else if (value == "tx+rx;") {
        info.stamp = StampHeader::tx_rx;
      } else {
        throw DatasetError(
            file, number,
            "expected \"Stamp: rx;\", \"Stamp: tx;\" or \"Stamp: tx+rx;\", got \"" + line + "\"");
      }
      continue;
    }
    const bool connection = w.size() == 3 && (w[2] == "[connected]" || w[2] == "[disconnected]") &&
                            w[0].front() == '[' && w[0].back() == ']';
    if (!connection || w[1].empty() || w[1].front() != '/')
      throw DatasetError(file, number,
                         "expected \"[<time>] /<port> [connected]\", got \"" + line + "\"");
    if (info.source.empty()) info.source = w[1];
    ++info.connections;
  }
  if (!have_type) throw DatasetError(file, 1, "empty file: expected \"Type: <type>;\"");
  if (info.source.empty())
    throw DatasetError(file, number + 1,
                       "no \"[<time>] /<port> [connected]\" line: the recording never had a "
                       "source, or the file was cut short");
  return info;
}

}  // namespace vtloc::dataset
