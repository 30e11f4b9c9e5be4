#pragma once
// The parsed content of .ini files and command lines: an ordered set of `key values...` entries
// and named groups (which nest), each remembering the file and line it came from so that errors
// about a value can say where the value was written. The YARP view of it is a Bottle:
// `(key v1 v2) ... (GROUP (k v) ...)` (to_bottle).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports {

class IniProperty;

struct IniOrigin {
  std::string file;  // a path, or "<command line>"
  int line = 0;      // 1-based; 0 when not tied to a line
};

struct IniEntry {
  std::string key;
  Bottle values;                       // the items after the key (empty for groups and flags)
  std::shared_ptr<IniProperty> group;  // non-null when the entry is a [group]
  IniOrigin origin;
};

class IniProperty {
 public:
  // The entry for `key`, or nullptr.
  const IniEntry* lookup(std::string_view key) const;
  // Sets `key`; a repeated key replaces the earlier values in place (the latest wins).
  IniEntry& put(std::string key, Bottle values, IniOrigin origin);
  // The group `name`, created if missing; an existing [name] is merged into, not replaced.
  // Throws ConfigError if `name` is already a plain key.
  IniProperty& group(const std::string& name, const IniOrigin& origin);
  // Merges `other` into this: plain keys replace, groups merge recursively.
  void merge(const IniProperty& other);

  const std::vector<IniEntry>& entries() const { return entries_; }
  std::vector<std::string> keys() const;
  bool empty() const { return entries_.empty(); }

  // YARP form: each entry as a list `(key values...)`, a group as `(name (k v) ...)`.
  Bottle to_bottle() const;
  // The entry as YARP's findGroup returns it: `key values...` or `name (k v) ...`.
  static Bottle entry_bottle(const IniEntry& e);

 private:
  std::vector<IniEntry> entries_;
};

}  // namespace vtloc::ports
