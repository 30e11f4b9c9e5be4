#include "name_registry.h"

#include <algorithm>

namespace vtloc::ports {

namespace {
constexpr const char* kAnonymousPrefix = "/tmp/port/";

std::optional<int> anonymous_number(const std::string& name) {
  const std::string prefix = kAnonymousPrefix;
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) return std::nullopt;
  int n = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9' || n > 100000000) return std::nullopt;
    n = n * 10 + (name[i] - '0');
  }
  return n;
}
}  // namespace

NameRegistry::NameRegistry(int first_socket, int last_socket)
    : first_socket_(first_socket), last_socket_(last_socket), next_socket_(first_socket) {}

std::string NameRegistry::allocate_anonymous_name() {
  int n;
  if (!free_anonymous_.empty()) {
    n = *free_anonymous_.begin();
    free_anonymous_.erase(free_anonymous_.begin());
  } else {
    n = next_anonymous_++;
  }
  return kAnonymousPrefix + std::to_string(n);
}

std::optional<int> NameRegistry::allocate_socket(const std::string& name) {
  // Sticky: the number this name had last, if nobody holds it now.
  if (auto p = preferred_.find(name); p != preferred_.end() && !in_use_.count(p->second)) {
    free_.erase(p->second);
    in_use_.insert(p->second);
    return p->second;
  }
  int socket;
  if (next_socket_ <= last_socket_) {
    socket = next_socket_++;
    while (in_use_.count(socket) && next_socket_ <= last_socket_) socket = next_socket_++;
    if (in_use_.count(socket)) return std::nullopt;
  } else if (!free_.empty()) {  // monotonic until the range is spent, then reuse
    socket = *free_.begin();
    free_.erase(free_.begin());
  } else {
    return std::nullopt;
  }
  in_use_.insert(socket);
  preferred_[name] = socket;
  return socket;
}

std::optional<Contact> NameRegistry::add(Contact c) {
  if (c.name.empty() || c.name == "...") {
    c.name = allocate_anonymous_name();
  } else if (c.name[0] == '=') {
    c.name = allocate_anonymous_name() + c.name;
  }
  remove(c.name);  // an existing record is replaced, as yarpserver does
  if (auto n = anonymous_number(c.name)) {
    free_anonymous_.erase(*n);
    next_anonymous_ = std::max(next_anonymous_, *n + 1);
  }
  if (c.port <= 0) {
    std::optional<int> socket = allocate_socket(c.name);
    if (!socket) return std::nullopt;
    c.port = *socket;
  } else if (c.port >= first_socket_ && c.port <= last_socket_) {
    in_use_.insert(c.port);  // a fixed number inside the range is not handed out twice
    free_.erase(c.port);
  }
  records_[c.name].contact = c;
  return c;
}

bool NameRegistry::remove(const std::string& name) {
  auto it = records_.find(name);
  if (it == records_.end()) return false;
  const int socket = it->second.contact.port;
  if (in_use_.erase(socket)) free_.insert(socket);
  if (auto n = anonymous_number(name)) free_anonymous_.insert(*n);
  records_.erase(it);
  return true;
}

std::optional<Contact> NameRegistry::find(const std::string& name) const {
  auto it = records_.find(name);
  if (it == records_.end()) return std::nullopt;
  return it->second.contact;
}

std::vector<Contact> NameRegistry::list(const std::string& prefix) const {
  std::vector<Contact> out;
  for (auto it = records_.lower_bound(prefix); it != records_.end(); ++it) {
    const std::string& name = it->first;
    if (name.compare(0, prefix.size(), prefix) != 0) break;
    if (prefix.empty() || name.size() == prefix.size() || name[prefix.size()] == '/' ||
        prefix.back() == '/') {
      out.push_back(it->second.contact);
    }
  }
  return out;
}

bool NameRegistry::set_property(const std::string& name, const std::string& key,
                                std::vector<std::string> values) {
  auto it = records_.find(name);
  if (it == records_.end()) return false;
  std::sort(values.begin(), values.end());
  it->second.properties[key] = std::move(values);
  return true;
}

std::optional<std::vector<std::string>> NameRegistry::property(const std::string& name,
                                                               const std::string& key) const {
  auto it = records_.find(name);
  if (it == records_.end()) return std::nullopt;
  auto p = it->second.properties.find(key);
  if (p == it->second.properties.end()) return std::vector<std::string>{};
  return p->second;
}

std::vector<NameRegistry::Saved> NameRegistry::records() const {
  std::vector<Saved> out;
  out.reserve(records_.size());
  for (const auto& [name, r] : records_) out.push_back({r.contact, r.properties});
  return out;
}

}  // namespace vtloc::ports
