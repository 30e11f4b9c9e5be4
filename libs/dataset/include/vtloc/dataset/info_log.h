#pragma once
// info.log of a dataset folder, as yarpdatadumper writes it (YARP 3.12.3, DumpThread::threadInit
// and writeSource):
//
//   Type: Bottle;                          (or Image; Image:jpg; Image:png; Depth; ...)
//   Stamp: rx;                             (rx, tx or tx+rx: see stamp_policy.h)
//   [1712345678.123456] /source/port [connected]
//   [1712345690.000001] /source/port [disconnected]
//
// one "[time] port [connected|disconnected]" line (time "%.6f", the receiver's clock) each
// time a connection into the dumper's port is made or lost. yarpdataplayer takes the word
// after "Type:" without its ';' as the type, skips a line containing "Stamp", and takes the
// second word of the next line as the port to replay on.
#include <cstddef>
#include <filesystem>
#include <string>

#include "vtloc/dataset/stamp_policy.h"

namespace vtloc::dataset {

/// The dumper's name for Bottle data (the one type vtloc records and replays so far).
inline constexpr const char* kBottleType = "Bottle";

/// The first two lines for data of `type` ("Bottle") with `header` stamps.
std::string info_header(const std::string& type, StampHeader header);
/// A connection line for `source` at `time` (s).
std::string info_connection_line(double time, const std::string& source, bool connected);

/// What a reader needs from info.log.
struct InfoLog {
  std::string type;                     // "Bottle", ...
  StampHeader stamp = StampHeader::rx;  // rx when the line is missing (older dumpers)
  std::string source;                   // the port of the first connection line
  std::size_t connections = 0;          // connection lines ([connected] and [disconnected])
};

/// Reads `file`. Throws DatasetError naming the file and line for a file that cannot be
/// opened, a missing or malformed Type line, an unknown Stamp value, or no connection line (a
/// dumper that never got a connection, or a file cut short).
InfoLog read_info_log(const std::filesystem::path& file);

}  // namespace vtloc::dataset
