#pragma once
// The engine shared by Port, BufferedPort and the RPC ports (YARP's PortCore): a listening
// socket with one thread per accepted connection, a set of outputs, the admin commands, and
// registration with the name server. Payloads are opaque object bytes (binary wire form).

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/name_client.h"
#include "vtloc/ports/protocol.h"

namespace vtloc::ports {

class TcpStream;
class TcpListener;
class KeptRegistration;
class OutputUnit;
struct InputUnit;

// The address a port binds and registers when PortOptions::bind_address is empty, chosen as a
// YARP port's (host_address.h): $YARP_IP (a prefix of a local address), else the address this
// machine reaches `name_server` from (127.0.0.1 for a name server on loopback), else 127.0.0.1.
// Nothing listens beyond loopback unless YARP_IP or the name server's address asks for it.
std::string default_bind_address(const std::optional<NameServerAddress>& name_server);

struct PortOptions {
  // "" (default): default_bind_address() of the name server the port registers with (none when
  // register_name is false), decided at open.
  std::string bind_address;
  std::string advertise_host;            // host registered with the name server (default: bind)
  int port_number = 0;                   // 0: the OS picks
  std::chrono::milliseconds timeout{0};  // reads/writes on established connections; 0 = none
  std::chrono::milliseconds handshake_timeout{10000};  // for the whole handshake, not per read
  /// A message must arrive whole within this of its first byte, or its connection is dropped
  /// (a peer that trickles bytes cannot hold a connection's thread and buffer).
  std::chrono::milliseconds message_timeout{30000};
  std::chrono::milliseconds connect_timeout{5000};
  std::size_t max_message_bytes = 64u << 20;  // larger messages are rejected before allocating
  std::size_t max_pending = 1024;             // strict BufferedPort readers: queue bound
  Dialect dialect = default_dialect();
  bool register_name = true;                     // with the name server at open / close
  std::optional<NameServerAddress> name_server;  // default: found from the YARP config
  bool allow_outputs = true;                     // false for RPC servers
  std::size_t max_outputs = std::numeric_limits<std::size_t>::max();  // 1 for RPC clients
  /// Connections into this port at once; more are closed on arrival (logged, rate-limited,
  /// counted in refusedInputs()). With the process-wide bound (set_max_total_inputs) it keeps a
  /// crowd of idle peers from exhausting descriptors and threads.
  std::size_t max_inputs = 256;
};

// One received data message.
struct Message {
  std::string object;    // the object's binary wire form
  std::string envelope;  // envelope text ("7 12.5"), "" if none
  std::string sender;
  Carrier carrier = Carrier::tcp;
  bool wants_reply = false;
  std::string remote_host;  // the sender's IP as this port sees it
  // Set by a handler that answers as YARP's appendText does: these bytes go back verbatim
  // instead of the reply Bottle (the name server's line replies).
  std::optional<std::string> raw_reply;
};

// Called in the connection's thread. For reply-wanted messages `reply` is non-null; what it
// holds afterwards is sent back (YARP clients hang on no reply, so an empty one is sent).
using MessageHandler = std::function<void(Message& msg, Bottle* reply)>;
// Serves connections whose magic is NAME_SER (the name server), given the stream.
using RawCarrierHandler = std::function<void(TcpStream& stream)>;

// How a reply goes back over a text carrier: as one line (a port's own reply), or as YARP's
// RFModule writes it (RFModuleRespondHandler::read): nothing for an empty reply, and a reply
// headed by [many] one line per item after it (a list item as its contents).
enum class TextReplies { as_is, rfmodule };

// The reply's text-carrier lines, each ending in CR LF.
std::string text_reply_lines(const Bottle& reply, TextReplies style);

class PortCore {
 public:
  PortCore();
  ~PortCore();
  PortCore(const PortCore&) = delete;
  PortCore& operator=(const PortCore&) = delete;

  void setHandler(MessageHandler h);  // before open()
  void setRawCarrierHandler(RawCarrierHandler h);
  void setTextReplies(TextReplies style) { text_replies_ = style; }  // before open()
  TextReplies textReplies() const { return text_replies_; }

  // Applies YARP_PORT_PREFIX / YARP_RENAME<safe> / YARP_PORTNUMBER<safe>, listens, registers.
  // Throws std::runtime_error with the reason (bad name, cannot listen, no name server).
  void open(const std::string& name, const PortOptions& opts = {});
  void close();  // idempotent; unregisters, closes every connection, joins every thread
  bool isOpen() const { return open_.load(); }
  const std::string& name() const { return name_; }
  Contact contact() const;
  const PortOptions& options() const { return opts_; }
  void setTimeout(std::chrono::milliseconds t) { opts_.timeout = t; }

  // ---- outputs. `why` receives the reason on failure.
  bool addOutput(const std::string& target, std::optional<Carrier> carrier = std::nullopt,
                 std::string* why = nullptr);
  bool addOutput(const Contact& target, Carrier carrier, std::string* why = nullptr);
  // The port command 'r': the input connection from `peer` becomes an output to it (its
  // handshake done, the stream handed over). False, nothing taken, when outputs are refused.
  bool adoptReversedInput(const std::string& peer, std::shared_ptr<TcpStream> stream,
                          Carrier carrier, std::string* why = nullptr);
  bool removeOutput(const std::string& target);
  bool removeInput(const std::string& source);
  std::vector<std::string> outputNames() const;
  std::vector<std::string> inputNames() const;
  std::size_t outputCount() const;
  std::size_t inputCount() const;
  /// Connections closed on arrival because max_inputs or the process-wide bound was reached.
  std::uint64_t refusedInputs() const { return refused_inputs_.load(); }

  // ---- writing
  // In the caller's thread, to each output in turn, each waiting for its ack (Port::write).
  // A failing output is dropped with a logged reason. Returns the outputs that got it.
  std::size_t write(std::string_view object, const std::string& envelope);
  // In the background (BufferedPort::write): each idle output takes the message, a busy one
  // skips it; strict first waits until every output is idle. Returns outputs that took it.
  std::size_t writeBackground(std::shared_ptr<const std::string> object,
                              const std::string& envelope, bool strict);
  void waitForWrites();
  // Request/reply on the (first) output. False with `why` on failure or timeout.
  bool request(std::string_view object, const std::string& envelope, Bottle& reply,
               std::string* why = nullptr);

  // ---- admin commands ([ver] [list] [add] [del] [help] [prop]), as received on 'a' messages.
  Bottle adminCommand(const Bottle& cmd);
  // ---- the other port commands ('*', '?', "/NAME", "!NAME", "~NAME"; port_commands.cpp):
  // performs one and returns its outcome as YARP's text lines (each ending in CR LF; "" for
  // 'r', which is acknowledged but not implemented).
  std::string portCommand(const std::string& command);
  /// What '*' answers (`yarp ping`): the port's address, then its outputs and inputs.
  std::string describe() const;

 private:
  friend struct InputServer;
  void acceptLoop();
  void announce();
  // On the registration keeper's thread: registers the name again if the name server lost it.
  void checkRegistration();
  void serve(std::shared_ptr<InputUnit> unit);
  // Joins the threads of finished connections (all: every connection, at close); from a
  // connection's own thread only those already returning (no two threads join each other).
  void reapInputs(bool all, bool exited_only = false);
  bool admitInput();  // under inputs_mutex_: within max_inputs and the process-wide bound
  void inputEnded();  // a connection's thread is about to return
  // As YARP's PortCoreInputUnit: a new input from a rooted sender ("/name") closes the older
  // inputs from the same sender (a restarted or reconnecting writer leaves no stale one).
  void replaceInputsFrom(const InputUnit& fresh);
  // Lets connections that are handling a message write their reply before close() cuts them.
  void waitForRepliesInFlight(std::chrono::milliseconds limit);
  std::vector<std::shared_ptr<OutputUnit>> snapshotOutputs();
  // [prop] (port_properties.cpp): get / set user properties, or describe the port itself
  // ([prop] [get] /own-name) or one of its connections ([prop] [get] /peer).
  Bottle propertyCommand(const Bottle& cmd);
  void addSelfDescription(Bottle& result) const;
  bool addConnectionDescription(Bottle& result, const std::string& peer) const;
  void dropOutput(const std::shared_ptr<OutputUnit>& u, const std::string& reason);

  std::string name_;
  PortOptions opts_;
  Contact contact_;
  bool registered_ = false;
  std::shared_ptr<KeptRegistration> kept_;  // while registered
  bool name_taken_logged_ = false;          // keeper's thread only
  bool server_unreachable_ = false;         // keeper's thread only
  std::atomic<bool> open_{false};
  MessageHandler handler_;
  RawCarrierHandler raw_handler_;
  TextReplies text_replies_ = TextReplies::as_is;
  std::unique_ptr<TcpListener> listener_;
  std::thread accept_thread_;
  mutable std::mutex inputs_mutex_;
  std::list<std::shared_ptr<InputUnit>> inputs_;
  mutable std::mutex outputs_mutex_;
  std::vector<std::shared_ptr<OutputUnit>> outputs_;
  std::atomic<std::uint64_t> refused_inputs_{0};
  std::atomic<long> main_tid_{-1};  // the accepting thread's id, as [prop] [get] reports it
  mutable std::mutex properties_mutex_;
  std::map<std::string, Value> properties_;  // [prop] [set] KEY VALUE
};

/// The process-wide bound on connections into all ports at once (default 4096); each port's
/// max_inputs applies too.
void set_max_total_inputs(std::size_t n);
std::size_t max_total_inputs();

/// A binary message above a port's max_message_bytes is discarded up to this size (the
/// connection stays); beyond it the connection is dropped.
inline constexpr std::size_t kOversizeDiscardCeiling = std::size_t{1} << 30;
/// Oversize messages dropped by this process's ports so far.
std::uint64_t oversize_messages_dropped();
void count_oversize_message();

}  // namespace vtloc::ports
