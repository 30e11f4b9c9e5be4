#pragma once
// One outgoing connection of a port (YARP's PortCoreOutputUnit): the sender side of the
// tcp / fast_tcp / text / text_ack carriers, used in the caller's thread (lockstep writes,
// requests) or posted (BufferedPort writes, skip-if-busy). A posted binary message is written
// at once from the caller's thread as far as the socket takes it without waiting; only a
// remainder goes to the background thread, and its ack is read by the next user of the
// connection (without waiting, or else the output counts as busy), so a message costs no
// thread hop. Text carriers are sent from the background thread.

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "vtloc/ports/name_client.h"
#include "vtloc/ports/port_core.h"
#include "vtloc/ports/protocol.h"
#include "vtloc/ports/tcp_stream.h"

namespace vtloc::ports {

class OutputUnit {
 public:
  OutputUnit(std::string target, Contact contact, Carrier carrier, const PortOptions& opts);
  ~OutputUnit();

  // Connects and performs the carrier handshake with our name as sender; throws on failure.
  void open(const std::string& sender_name);
  // Takes over a connection whose handshake is done: an input the peer reversed with the port
  // command 'r' (PortCoreInputUnit swaps the route and adds it as an output).
  void adopt(std::shared_ptr<TcpStream> stream);
  // Sends one message; with `reply`, waits for and parses the reply. Throws on failure.
  void send(std::string_view object, const std::string& envelope, Bottle* reply);
  // Background: true if it was idle and took the message.
  bool post(std::shared_ptr<const std::string> object, const std::string& envelope);
  void wait_idle();
  // Graceful close: 'q' and its ack when the connection is idle, else abort. Joins the thread.
  void stop();

  const std::string& target() const { return target_; }
  Carrier carrier() const { return carrier_; }
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

 private:
  void background_loop();
  void send_locked(std::string_view object, const std::string& envelope, Bottle* reply);
  bool post_direct(std::shared_ptr<const std::string> object, const std::string& envelope);
  // Under send_mutex_: finish the previous posted message (its remainder, its owed ack).
  void finish_previous();
  void write_rest();
  void fail(const std::exception& e);  // under send_mutex_ or in the background thread
  void read_ack();
  Bottle read_binary_reply();

  std::string target_;
  Contact contact_;
  Carrier carrier_;
  PortOptions opts_;
  std::timed_mutex send_mutex_;
  std::shared_ptr<TcpStream> stream_;
  // under send_mutex_: the unsent tail of a posted message, and whether its ack is owed
  std::string rest_head_;
  std::shared_ptr<const std::string> rest_object_;
  std::string_view rest_body_;
  bool ack_owed_ = false;
  // background sender state
  std::mutex m_;
  std::condition_variable cv_;
  std::thread thread_;
  std::shared_ptr<const std::string> pending_;
  std::string pending_envelope_;
  bool flush_requested_ = false;  // binary: the background thread should write the remainder
  bool busy_ = false;             // text: the background thread has a message
  bool stopping_ = false;
  std::atomic<bool> failed_{false};
  std::string failure_;
};

}  // namespace vtloc::ports
