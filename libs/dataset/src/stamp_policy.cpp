#include "vtloc/dataset/stamp_policy.h"

namespace vtloc::dataset {

StampHeader stamp_header(StampFlags flags) {
  if (flags.tx_time && flags.rx_time) return StampHeader::tx_rx;
  if (flags.tx_time) return StampHeader::tx;
  return StampHeader::rx;  // also with neither flag, as the dumper writes it
}

std::string stamp_header_name(StampHeader h) {
  switch (h) {
    case StampHeader::tx:
      return "tx";
    case StampHeader::tx_rx:
      return "tx+rx";
    case StampHeader::rx:
      break;
  }
  return "rx";
}

std::size_t stamp_columns(StampHeader h) { return h == StampHeader::tx_rx ? 2 : 1; }

LineStamps line_stamps(StampFlags flags, const std::optional<ports::Stamp>& envelope,
                       double rx_now) {
  // yarp::os::Stamp is valid when its count is >= 0; a missing envelope leaves (-1, 0.0).
  const bool valid = envelope && envelope->seq >= 0;
  LineStamps out;
  out.seq = envelope ? envelope->seq : -1;
  if (flags.tx_time || (valid && !flags.rx_time))
    out.stamps.push_back(envelope ? envelope->time : 0.0);
  if (flags.rx_time || !valid) out.stamps.push_back(rx_now);
  return out;
}

}  // namespace vtloc::dataset
