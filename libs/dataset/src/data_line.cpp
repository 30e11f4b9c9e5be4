#include "vtloc/dataset/data_line.h"

#include <cstdio>
#include <limits>
#include <stdexcept>

#include "vtloc/ports/dialect.h"

namespace vtloc::dataset {

std::string format_stamp(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", seconds);
  return buf;
}

std::string format_data_line(const LineStamps& stamps, std::string_view message_text) {
  std::string line = std::to_string(stamps.seq);
  line += ' ';
  for (std::size_t i = 0; i < stamps.stamps.size(); ++i) {
    if (i > 0) line += ' ';
    line += format_stamp(stamps.stamps[i]);
  }
  line += ' ';
  line += message_text;
  line += '\n';
  return line;
}

DataRecord parse_data_line(std::string_view line, std::size_t columns) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // a file copied via Windows
  ports::Bottle b;
  try {
    // YARP 3.x's token rules: yarpdataplayer parses the line with yarp::os::Bottle(line).
    b = ports::Bottle::fromString(line, ports::Dialect::yarp3);
  } catch (const std::exception& e) {
    throw std::invalid_argument(std::string("not Bottle text: ") + e.what());
  }
  if (b.empty()) throw std::invalid_argument("empty line");
  const ports::Value& seq = b.get(0);
  if (!seq.isInteger() || seq.asInt64() < std::numeric_limits<std::int32_t>::min() ||
      seq.asInt64() > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument("the first item (the sequence number) is not a 32-bit integer: " +
                                seq.toString());
  DataRecord r;
  r.seq = seq.asInt32();
  for (std::size_t i = 1; i <= columns; ++i) {
    if (i >= b.size())
      throw std::invalid_argument("missing time stamp " + std::to_string(i) + " of " +
                                  std::to_string(columns));
    if (!b.get(i).isNumber())
      throw std::invalid_argument("time stamp " + std::to_string(i) +
                                  " is not a number: " + b.get(i).toString());
    r.stamps.push_back(b.get(i).asFloat64());
  }
  auto& items = b.items();
  r.message.items().assign(std::make_move_iterator(items.begin() + static_cast<long>(columns) + 1),
                           std::make_move_iterator(items.end()));
  return r;
}

}  // namespace vtloc::dataset
