#pragma once
// Port: YARP's lossless port. write() sends to every output in the caller's thread and waits
// for each ack; a reader without callback acks only after read() took the message (lockstep:
// a slow reader slows the writer). read(x, true) must be followed by reply().

#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "vtloc/ports/envelope.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/port_core.h"
#include "vtloc/ports/portable.h"
#include "vtloc/ports/sig_types.h"

namespace vtloc::ports {

class Port {
 public:
  Port();
  ~Port();
  Port(const Port&) = delete;
  Port& operator=(const Port&) = delete;

  void open(const std::string& name, const PortOptions& opts = {});  // throws with the reason
  void close();
  bool isOpen() const { return core_.isOpen(); }
  const std::string& name() const { return core_.name(); }
  PortCore& core() { return core_; }

  bool addOutput(const std::string& target, std::optional<Carrier> carrier = std::nullopt,
                 std::string* why = nullptr) {
    return core_.addOutput(target, carrier, why);
  }
  bool addOutput(const Contact& c, Carrier carrier = Carrier::tcp, std::string* why = nullptr) {
    return core_.addOutput(c, carrier, why);
  }
  void setTimeout(std::chrono::milliseconds t) { core_.setTimeout(t); }

  // Envelope for the next writes (a Stamp or any Portable with a text form, envelope.h); with
  // auto-stamping every write gets a Stamp of seq+1 and the time now.
  void setEnvelope(const Stamp& s) { envelope_.set(s); }  // also setEnvelope({seq, time})
  template <Portable E>
  void setEnvelope(const E& e) {
    envelope_.set(e);
  }
  void setAutoStamp(bool on) { envelope_.setAutoStamp(on); }
  // The envelope of the last message read, as a Stamp, a Bottle or any Portable (false if it
  // had none or it does not read as E).
  template <Portable E>
  bool getEnvelope(E& e) const {
    return envelope_from_text(lastEnvelope(), e);
  }

  // False, nothing sent, for a value YARP's readers refuse (empty Vector, Matrix, PointCloud).
  template <Portable T>
  bool write(const T& v) {
    if (refused_by_yarp_readers(v)) {
      log_warn(name() + ": empty message not sent (YARP's readers refuse a zero-length vector)");
      return false;
    }
    std::string bytes;
    write_wire(v, bytes, core_.options().dialect);
    // True when some output took it, or there was none to take it (as YARP's write).
    const std::size_t outputs = core_.outputCount();
    return core_.write(bytes, nextEnvelope()) > 0 || outputs == 0;
  }
  // Writes and waits for a reply (to the first output).
  template <Portable T>
  bool write(const T& v, Bottle& reply, std::string* why = nullptr) {
    std::string bytes;
    write_wire(v, bytes, core_.options().dialect);
    return core_.request(bytes, nextEnvelope(), reply, why);
  }

  // Blocks for the next message (false when closed/interrupted, or it did not decode as T).
  template <Portable T>
  bool read(T& v, bool will_reply = false) {
    Message* m = take(will_reply);
    if (m == nullptr) return false;
    try {
      BottleLimits limits;
      limits.max_bytes = core_.options().max_message_bytes;
      read_wire(v, m->object, core_.options().dialect, limits);
    } catch (const std::exception& e) {
      log_warn(name() + ": message from " + m->sender + " ignored: " + e.what());
      release();
      return false;
    }
    if (!will_reply || !slot_reply_) release();
    return true;
  }
  // Answers the message taken by read(x, true).
  void reply(const Bottle& b);
  // Releases blocked read() calls (they return false).
  void interrupt();

  // Callback in the connection's thread instead of read() (set before open()). `reply` is
  // null unless the sender waits for one.
  void setReader(std::function<void(const Message& msg, Bottle* reply)> cb) {
    callback_ = std::move(cb);
  }
  // How replies go back over text carriers (port_core.h; set before open()).
  void setTextReplies(TextReplies style) { core_.setTextReplies(style); }

 private:
  std::string nextEnvelope() { return envelope_.next(); }
  std::string lastEnvelope() const;
  void onMessage(Message& msg, Bottle* reply);
  Message* take(bool will_reply);
  void release();

  PortCore core_;
  std::function<void(const Message&, Bottle*)> callback_;
  OutgoingEnvelope envelope_;
  mutable std::mutex m_;
  std::condition_variable cv_;
  Message* slot_ = nullptr;
  Bottle* slot_reply_ = nullptr;
  bool taken_ = false;
  bool released_ = false;
  bool closing_ = false;
  bool interrupted_ = false;
  std::string last_envelope_;
};

}  // namespace vtloc::ports
