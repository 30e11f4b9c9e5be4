#include "subscriptions.h"

#include <algorithm>
#include <tuple>

namespace vtloc::ports {

ParsedName parse_port_name(const std::string& text) {
  // "tcp:/p" -> carrier tcp, port /p; "/p" -> port /p. YARP's clients write a carrier and a
  // port name as Contact::toString does, "tcp:/" + "/p" = "tcp://p" (a persistent connection
  // from NetworkClock arrives so): that is port /p too.
  const std::size_t sep = text.find(":/");
  if (sep == std::string::npos || sep == 0 || text[0] == '/') return {"", text};
  const bool doubled = text.compare(sep, 3, "://") == 0;
  return {text.substr(0, sep), text.substr(sep + (doubled ? 2 : 1))};
}

std::vector<Subscriptions::Action> Subscriptions::subscribe(const std::string& src_full,
                                                            const std::string& dest_full,
                                                            const std::string& mode) {
  unsubscribe(src_full, dest_full);
  const ParsedName src = parse_port_name(src_full);
  const ParsedName dest = parse_port_name(dest_full);
  if (src.carrier == "topic") set_topic(src.port, true);
  if (dest.carrier == "topic") set_topic(dest.port, true);
  wishes_.push_back({src.port, dest.port, src_full, dest_full, mode});
  std::sort(wishes_.begin(), wishes_.end(), [](const Wish& a, const Wish& b) {
    return std::tie(a.src, a.dest) < std::tie(b.src, b.dest);
  });
  if (is_topic(src.port)) return hookup(dest.port);
  if (is_topic(dest.port)) return hookup(src.port);
  if (both_live(src.port, dest.port)) return {{src_full, dest_full}};
  return {};
}

bool Subscriptions::unsubscribe(const std::string& src_full, const std::string& dest_full) {
  const std::string src = parse_port_name(src_full).port;
  const std::string dest = parse_port_name(dest_full).port;
  std::erase_if(wishes_, [&](const Wish& w) { return w.src == src && w.dest == dest; });
  return true;  // yarpserver answers [ok] whether or not the wish existed
}

std::vector<Subscriptions::Wish> Subscriptions::list(const std::string& port) const {
  std::vector<Wish> out;
  for (const Wish& w : wishes_)
    if (port.empty() || w.src == port || w.dest == port) out.push_back(w);
  return out;
}

bool Subscriptions::both_live(const std::string& a, const std::string& b) const {
  return live_.count(a) && live_.count(b);
}

std::vector<Subscriptions::Action> Subscriptions::hookup(const std::string& port) const {
  std::vector<Action> out;
  for (const Wish& w : wishes_) {
    if ((w.src == port || w.dest == port) && !is_topic(w.src) && !is_topic(w.dest) &&
        both_live(w.src, w.dest)) {
      out.push_back({w.src_full, w.dest_full});
    }
  }
  // Through a topic: SRC -> topic and topic -> DEST make SRC -> DEST.
  for (const Wish& in : wishes_) {
    if (!is_topic(in.dest)) continue;
    for (const Wish& on : wishes_) {
      if (on.src != in.dest || is_topic(on.dest)) continue;
      if ((in.src == port || on.dest == port) && both_live(in.src, on.dest))
        out.push_back({in.src_full, on.dest_full});
    }
  }
  return out;
}

std::vector<Subscriptions::Action> Subscriptions::announce(const std::string& port, int activity) {
  if (activity > 0) {
    live_.insert(port);
    return hookup(port);
  }
  live_.erase(port);
  if (activity < 0) {  // closed: wishes tied to this end expire
    std::erase_if(wishes_, [&](const Wish& w) {
      return (w.mode == "from" && w.src == port) || (w.mode == "to" && w.dest == port);
    });
  }
  return {};
}

void Subscriptions::set_topic(const std::string& topic, bool active) {
  if (active) {
    topics_.insert(topic);
  } else {
    topics_.erase(topic);
  }
}

}  // namespace vtloc::ports
