#pragma once
// Persistent connections, as yarpserver's Subscriber keeps them (serversql SubscriberOnSql):
// `subscribe SRC DEST [from|to]` stores a wish; whenever a port announces itself, every wish
// whose two ends are announced (directly, or through a topic: SRC -> topic -> DEST) is returned
// to be connected. `from`/`to` wishes expire when their source/destination port closes.
#include <set>
#include <string>
#include <vector>

namespace vtloc::ports {

/// A port name as `yarp connect` writes it: "/p", or "carrier:/" + "/p" ("tcp://p").
struct ParsedName {
  std::string carrier;  ///< "" when none was given
  std::string port;
};
ParsedName parse_port_name(const std::string& text);

class Subscriptions {
 public:
  struct Wish {
    std::string src, dest;            ///< port names
    std::string src_full, dest_full;  ///< as given (with carriers)
    std::string mode;                 ///< "", "from" or "to"
  };
  /// A connection to make (connect) or drop (disconnect): SRC_FULL -> DEST_FULL.
  struct Action {
    std::string src_full, dest_full;
  };

  /// Adds (or replaces) a wish; returns the connection to make now if both ends are live.
  std::vector<Action> subscribe(const std::string& src_full, const std::string& dest_full,
                                const std::string& mode);
  bool unsubscribe(const std::string& src_full, const std::string& dest_full);
  /// Wishes involving `port` (all when empty), ordered by source then destination.
  std::vector<Wish> list(const std::string& port = "") const;

  /// A port announced itself (activity 1), was found dead (0) or closed (-1). Returns the
  /// connections to make now that it is live.
  std::vector<Action> announce(const std::string& port, int activity);
  bool live(const std::string& port) const { return live_.count(port) > 0; }

  void set_topic(const std::string& topic, bool active);
  bool is_topic(const std::string& name) const { return topics_.count(name) > 0; }
  std::vector<std::string> topics() const { return {topics_.begin(), topics_.end()}; }

  std::size_t size() const { return wishes_.size(); }

 private:
  std::vector<Action> hookup(const std::string& port) const;
  bool both_live(const std::string& a, const std::string& b) const;

  std::vector<Wish> wishes_;
  std::set<std::string> live_;
  std::set<std::string> topics_;
};

}  // namespace vtloc::ports
