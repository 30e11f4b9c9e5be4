#include "vtloc/ports/ini_property.h"

#include "vtloc/ports/ini_error.h"

namespace vtloc::ports {

const IniEntry* IniProperty::lookup(std::string_view key) const {
  for (const auto& e : entries_) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

IniEntry& IniProperty::put(std::string key, Bottle values, IniOrigin origin) {
  for (auto& e : entries_) {
    if (e.key == key) {
      e.values = std::move(values);
      e.group.reset();
      e.origin = std::move(origin);
      return e;
    }
  }
  entries_.push_back(IniEntry{std::move(key), std::move(values), nullptr, std::move(origin)});
  return entries_.back();
}

IniProperty& IniProperty::group(const std::string& name, const IniOrigin& origin) {
  for (auto& e : entries_) {
    if (e.key != name) continue;
    if (!e.group) {
      throw ConfigError(origin.file, origin.line,
                        "group [" + name + "] has the name of a key defined at " + e.origin.file +
                            (e.origin.line > 0 ? ":" + std::to_string(e.origin.line) : ""));
    }
    return *e.group;
  }
  entries_.push_back(IniEntry{name, Bottle(), std::make_shared<IniProperty>(), origin});
  return *entries_.back().group;
}

void IniProperty::merge(const IniProperty& other) {
  for (const auto& e : other.entries_) {
    if (e.group) {
      const IniEntry* mine = lookup(e.key);
      if (mine != nullptr && !mine->group) {
        put(e.key, Bottle(), e.origin);  // a group replaces a plain key of the same name
        for (auto& x : entries_) {
          if (x.key == e.key) x.group = std::make_shared<IniProperty>();
        }
      }
      group(e.key, e.origin).merge(*e.group);
    } else {
      put(e.key, e.values, e.origin);
    }
  }
}

std::vector<std::string> IniProperty::keys() const {
  std::vector<std::string> out;
  out.reserve(entries_.size());
  for (const auto& e : entries_) out.push_back(e.key);
  return out;
}

Bottle IniProperty::entry_bottle(const IniEntry& e) {
  Bottle b;
  b.addString(e.key);
  if (e.group) {
    for (const auto& sub : e.group->entries_) b.add(Value::makeList(entry_bottle(sub)));
  } else {
    b.append(e.values);
  }
  return b;
}

Bottle IniProperty::to_bottle() const {
  Bottle b;
  for (const auto& e : entries_) b.add(Value::makeList(entry_bottle(e)));
  return b;
}

}  // namespace vtloc::ports
