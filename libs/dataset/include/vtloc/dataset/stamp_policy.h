#pragma once
// Which time stamps a data.log line carries, as yarpdatadumper (YARP 3.12.3,
// src/commands/yarpdatadumper/main.cpp, DumpPort::onRead and DumpTimeStamp) decides them:
//
//   flags (--txTime, --rxTime)  envelope valid (seq >= 0)  stamps written     info.log
//   neither                     yes                        tx                 "Stamp: rx;"
//   neither                     no                         rx                 "Stamp: rx;"
//   rxTime                      any                        rx                 "Stamp: rx;"
//   txTime                      yes                        tx                 "Stamp: tx;"
//   txTime                      no                         tx (0.0), rx       "Stamp: tx;"
//   both                        any                        tx, rx             "Stamp: tx+rx;"
//
// tx is the envelope's time (the sender's), rx the receiver's clock when the message arrived;
// tx always comes first. The sequence number is the envelope's count, -1 without an envelope
// (yarp::os::Stamp's default). The table's quirks (the default's header says rx while the
// lines hold the sender's time; txTime without an envelope writes two stamps under a one-stamp
// header) are the dumper's, kept so that both tools read vtloc's files as they read YARP's.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "vtloc/ports/sig_types.h"

namespace vtloc::dataset {

/// The dumper's two flags.
struct StampFlags {
  bool rx_time = false;
  bool tx_time = false;
};

/// What info.log's second line says: how many stamps a line of data.log starts with.
enum class StampHeader { rx, tx, tx_rx };

StampHeader stamp_header(StampFlags flags);
/// "rx", "tx" or "tx+rx" (info.log writes it followed by ';').
std::string stamp_header_name(StampHeader h);
/// The stamp columns a reader skips before the message: 2 for tx+rx, else 1.
std::size_t stamp_columns(StampHeader h);

/// The start of one data.log line: the sequence number and the stamps, tx first.
struct LineStamps {
  std::int32_t seq = -1;
  std::vector<double> stamps;
};

/// The stamps the dumper writes for a message with `envelope` (nullopt: none, or not a valid
/// Stamp) received at `rx_now` (seconds, the receiver's clock).
LineStamps line_stamps(StampFlags flags, const std::optional<ports::Stamp>& envelope,
                       double rx_now);

}  // namespace vtloc::dataset
