#pragma once
// One line of data.log, as yarpdatadumper writes it (YARP 3.12.3, DumpThread::run):
//
//   <seq> <stamp> [<stamp>] <message>\n
//
// seq is the envelope's count (a decimal int, -1 without an envelope); each stamp is printed
// with std::fixed at the stream's default precision, i.e. printf("%.6f"); one space separates
// the fields, also before an empty message ("3 12.500000 \n"); the message is the Bottle's
// toString() (for images, the file name and the pixel code, e.g. "00000012.ppm [rgb]").
//
// yarpdataplayer reads a line back as one Bottle (its text parser), takes item 1 as the time
// and the items after the stamps as the message; parse_data_line() does the same, knowing the
// number of stamp columns from info.log.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/dataset/stamp_policy.h"
#include "vtloc/ports/bottle.h"

namespace vtloc::dataset {

/// The line for `message_text` (a Bottle's toString()), ending in '\n'.
std::string format_data_line(const LineStamps& stamps, std::string_view message_text);

/// A stamp as the dumper prints it ("%.6f").
std::string format_stamp(double seconds);

/// One parsed line: the sequence number, the stamps and the message.
struct DataRecord {
  std::int32_t seq = -1;
  std::vector<double> stamps;  // stamp_columns of them, tx first
  ports::Bottle message;
  std::size_t line = 0;  // 1-based line in data.log
};

/// Parses `line` (without its '\n') with `columns` stamps. Throws std::invalid_argument saying
/// what is wrong (unbalanced text, a missing or non-integer sequence number, a missing or
/// non-numeric stamp).
DataRecord parse_data_line(std::string_view line, std::size_t columns);

}  // namespace vtloc::dataset
