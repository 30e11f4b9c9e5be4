#include "vtloc/ports/bottle.h"

namespace vtloc::ports {

Bottle::Bottle(std::string_view text) : Bottle(fromString(text)) {}

Bottle& Bottle::addList() {
  items_.push_back(Value::makeList(Bottle()));
  return *items_.back().asList();
}

void Bottle::append(const Bottle& other) {
  items_.insert(items_.end(), other.items_.begin(), other.items_.end());
}

const Value& Bottle::get(std::size_t i) const {
  static const Value null;
  return i < items_.size() ? items_[i] : null;
}

Bottle Bottle::tail() const {
  Bottle b;
  if (items_.size() > 1) b.items_.assign(items_.begin() + 1, items_.end());
  return b;
}

namespace {
bool is_key(const Value& v, std::string_view key) {
  return (v.isString() || v.isVocab()) && v.asString() == key;
}
}  // namespace

const Value& Bottle::find(std::string_view key) const {
  static const Value null;
  for (std::size_t i = 0; i < items_.size(); ++i) {
    const Value& v = items_[i];
    if (is_key(v, key)) return get(i + 1);
    if (const Bottle* sub = v.asList();
        sub != nullptr && sub->size() > 0 && is_key(sub->get(0), key))
      return sub->get(1);
  }
  return null;
}

bool Bottle::hasGroup(std::string_view key) const {
  for (const Value& v : items_)
    if (const Bottle* sub = v.asList();
        sub != nullptr && sub->size() > 0 && is_key(sub->get(0), key))
      return true;
  return false;
}

Bottle Bottle::findGroup(std::string_view key) const {
  for (const Value& v : items_)
    if (const Bottle* sub = v.asList();
        sub != nullptr && sub->size() > 0 && is_key(sub->get(0), key))
      return *sub;
  return {};
}

}  // namespace vtloc::ports
