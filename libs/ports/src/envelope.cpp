#include "vtloc/ports/envelope.h"

#include "vtloc/ports/time.h"

namespace vtloc::ports {

std::string OutgoingEnvelope::next() {
  if (auto_stamp_) {
    Stamp s = stamp_.value_or(Stamp{-1, 0.0});
    s.seq += 1;
    s.time = Time::now();  // as Stamp::update: the process's clock (a network clock if set)
    set(s);
  }
  if (text_) return *text_;
  return stamp_ ? stamp_->toText() : std::string();
}

}  // namespace vtloc::ports
