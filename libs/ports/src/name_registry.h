#pragma once
// The name server's records, as yarpserver keeps them (serversql NameServiceOnTriples and
// AllocatorOnTriples): one contact and a set of properties per port name, socket numbers handed
// out in increasing order from the server's port + 2 and kept per name when free again, and
// anonymous names /tmp/port/N. Every operation is O(log n) in the number of records.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "vtloc/ports/name_client.h"

namespace vtloc::ports {

class NameRegistry {
 public:
  /// Sockets come from [first_socket, last_socket]; yarpserver uses its own port + 2 and + 9999.
  NameRegistry(int first_socket, int last_socket);

  /// Registers (or replaces) `c`; a port number <= 0 is allocated, "..." or "" names are made
  /// anonymous (/tmp/port/N) and names starting with '=' get an anonymous prefix. Returns the
  /// registered contact, or nullopt when every socket number is in use.
  std::optional<Contact> add(Contact c);
  /// Removes a record and frees its socket number and anonymous name; false if unknown.
  bool remove(const std::string& name);
  std::optional<Contact> find(const std::string& name) const;
  /// Records in name order; with a prefix, those named `prefix`, `prefix/...`, or starting with
  /// a prefix that ends in '/' (yarpserver's cmdList rule).
  std::vector<Contact> list(const std::string& prefix = "") const;

  /// Replaces a property's values (kept sorted, as yarpserver's database returns them); false
  /// for an unknown name.
  bool set_property(const std::string& name, const std::string& key,
                    std::vector<std::string> values);
  /// nullopt for an unknown name; an empty list for an unknown key.
  std::optional<std::vector<std::string>> property(const std::string& name,
                                                   const std::string& key) const;

  std::size_t size() const { return records_.size(); }

  using Properties = std::map<std::string, std::vector<std::string>>;
  struct Saved {
    Contact contact;
    Properties properties;
  };
  /// Every record in name order (for the port database).
  std::vector<Saved> records() const;

 private:
  struct Record {
    Contact contact;
    Properties properties;
  };
  std::optional<int> allocate_socket(const std::string& name);
  std::string allocate_anonymous_name();

  int first_socket_;
  int last_socket_;
  int next_socket_;                       // the next never-used socket number
  std::set<int> in_use_;                  // allocated socket numbers
  std::set<int> free_;                    // allocated once, released since
  std::map<std::string, int> preferred_;  // the socket a name had last
  int next_anonymous_ = 1;
  std::set<int> free_anonymous_;  // /tmp/port/N released
  std::map<std::string, Record> records_;
};

}  // namespace vtloc::ports
