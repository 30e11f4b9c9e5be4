#include "vtloc/ports/envelope.h"

#include <chrono>

namespace vtloc::ports {

std::string OutgoingEnvelope::next() {
  if (auto_stamp_) {
    Stamp s = stamp_.value_or(Stamp{-1, 0.0});
    s.seq += 1;
    s.time =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    set(s);
  }
  if (text_) return *text_;
  return stamp_ ? stamp_->toText() : std::string();
}

}  // namespace vtloc::ports
