#pragma once
// A name server speaking YARP's protocol (§1.2-1.5), so stock YARP tools work against it:
// NAME_SER line connections (prefix skipped by byte count, replies ending in
// "*** end of message" or a "[" line, the client closes first), and ordinary port
// connections (yarp rpc /root, NetworkBase::write) whose Bottles are the same commands.
// Commands and replies follow yarpserver (serversql NameServiceOnTriples and Subscriber):
// register/unregister/query/list/set/get/check/route/gc/help/runners, the `bot` prefix for
// Bottle replies, anonymous names, sticky socket numbers, and persistent connections
// (subscribe/unsubscribe/announce/topic) that are made again whenever both ends announce.

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/port_core.h"

namespace vtloc::ports {

class NameRegistry;
class Subscriptions;

struct NameServerOptions {
  std::string ip = "127.0.0.1";  // bind address; loopback unless asked
  int port = 10000;              // 0: the OS picks
  std::string name_space = "/root";
  /// Port database file (yarpserver's --portdb): registrations survive a restart. ":memory:"
  /// (the default, as yarpserver's) keeps them in memory only.
  std::string port_db = ":memory:";
};

class NameServer {
 public:
  explicit NameServer(NameServerOptions opts);
  ~NameServer();
  void start();  // throws std::runtime_error if it cannot listen
  void stop();
  NameServerAddress address() const;

  /// One command as yarpserver's services answer it: the reply Bottle in yarpserver's internal
  /// form (first item "old" for line replies, otherwise a Bottle reply). `peer` is the client's
  /// IP. Persistent connections that become possible are made in the background.
  Bottle apply(const Bottle& cmd, const std::string& peer);
  /// The exact bytes sent back for one request line on a NAME_SER connection.
  std::string replyText(std::string_view line, const std::string& peer);

 private:
  struct Connection {
    std::string src_full, dest_full;
  };
  Bottle apply_locked(Bottle cmd, const std::string& peer, std::vector<Connection>& todo);
  bool apply_subscriber(const Bottle& cmd, Bottle& reply, std::vector<Connection>& todo);
  void apply_names(Bottle cmd, const std::string& peer, bool bottle_mode, Bottle& reply,
                   std::vector<Connection>& todo);
  void add_query(const std::string& name, bool bottle_mode, bool nested, Bottle& reply) const;
  void add_get(const std::string& name, const std::string& key, bool bottle_mode,
               Bottle& reply) const;
  void unregister_locked(const std::string& name);
  void connect_worker();
  // Saves the port database (at most every kSavePeriod) and removes the restored registrations
  // of ports that are gone, outside the lock.
  void maintenance_worker();
  // Removes the registrations of ports that refuse a TCP connection (`gc`; the restored records
  // at start). Returns how many were removed.
  std::size_t collect_garbage();
  // For `register NAME ...` (NAME at first + 1): the live port that holds NAME at another
  // address, if any (a name in use is not taken over silently; unregister it first).
  std::optional<Contact> live_holder(const Bottle& cmd, std::size_t first);
  void save_if_dirty();
  bool persistent() const { return opts_.port_db != ":memory:"; }

  NameServerOptions opts_;
  PortCore port_;
  std::mutex m_;
  std::unique_ptr<NameRegistry> registry_;
  std::unique_ptr<Subscriptions> subscriptions_;

  // Persistent connections are made by one worker, outside the lock: making one asks this
  // server for the ports' addresses.
  std::mutex work_m_;
  std::condition_variable work_cv_;
  std::deque<Connection> work_;
  bool stopping_ = false;
  std::thread worker_;
  std::thread maintenance_;
  std::condition_variable maintenance_cv_;  // with work_m_
  bool dirty_ = false;                      // under m_: the port database is behind the registry
  bool save_failed_ = false;                // maintenance thread only: said once per failure
};

}  // namespace vtloc::ports
