#include "vtloc/mupf/contact_persistence.h"

#include <stdexcept>

namespace vtloc::mupf {

ContactPersistence::ContactPersistence(ContactPersistenceOptions options) : options_(options) {
  if (options_.readings < 1 || !(options_.radius > 0))
    throw std::invalid_argument("contact persistence: readings >= 1 and radius > 0");
}

std::vector<geometry::Vector3> ContactPersistence::filter(
    const std::vector<geometry::Vector3>& raw) {
  std::vector<geometry::Vector3> kept;
  const double r2 = options_.radius * options_.radius;
  for (const auto& p : raw) {
    bool persisted = history_.size() + 1 >= options_.readings;
    for (const auto& set : history_) {
      bool near = false;
      for (const auto& q : set) near = near || (p - q).squaredNorm() <= r2;
      persisted = persisted && near;
    }
    if (persisted) kept.push_back(p);
  }
  if (options_.readings > 1) {
    history_.push_back(raw);
    while (history_.size() > options_.readings - 1) history_.pop_front();
  }
  return kept;
}

}  // namespace vtloc::mupf
