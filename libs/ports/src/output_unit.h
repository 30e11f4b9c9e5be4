#pragma once
// One outgoing connection of a port (YARP's PortCoreOutputUnit): the sender side of the
// tcp / fast_tcp / text / text_ack carriers, used in the caller's thread (lockstep writes,
// requests) or from its own background thread (BufferedPort writes, skip-if-busy).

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
  // Sends one message; with `reply`, waits for and parses the reply. Throws on failure.
  void send(std::string_view object, const std::string& envelope, Bottle* reply);
  // Background: true if it was idle and took the message.
  bool post(std::shared_ptr<const std::string> object, const std::string& envelope);
  void waitIdle();
  // Graceful close: 'q' and its ack when the connection is idle, else abort. Joins the thread.
  void stop();

  const std::string& target() const { return target_; }
  Carrier carrier() const { return carrier_; }
  bool failed() const { return failed_; }
  const std::string& failure() const { return failure_; }

 private:
  void backgroundLoop();
  void sendLocked(std::string_view object, const std::string& envelope, Bottle* reply);
  void readAck();
  Bottle readBinaryReply();

  std::string target_;
  Contact contact_;
  Carrier carrier_;
  PortOptions opts_;
  std::timed_mutex send_mutex_;
  std::unique_ptr<TcpStream> stream_;
  // background sender state
  std::mutex m_;
  std::condition_variable cv_;
  std::thread thread_;
  std::shared_ptr<const std::string> pending_;
  std::string pending_envelope_;
  bool busy_ = false;
  bool stopping_ = false;
  std::atomic<bool> failed_{false};
  std::string failure_;
};

}  // namespace vtloc::ports
