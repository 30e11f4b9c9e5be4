#pragma once
// BufferedPort<T>: YARP's buffered port. Writes go out in the background (one sender per
// output; a busy output skips the message, so a slow reader never blocks the writer). The
// reader acks at once and keeps only the newest message unless strict, in which case it
// queues up to PortOptions::max_pending messages (then the connection waits: no loss).

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "vtloc/ports/envelope.h"
#include "vtloc/ports/log.h"
#include "vtloc/ports/port_core.h"
#include "vtloc/ports/portable.h"
#include "vtloc/ports/sig_types.h"

namespace vtloc::ports {

template <Portable T>
class BufferedPort {
 public:
  BufferedPort() {
    core_.setHandler([this](Message& msg, Bottle*) { onMessage(msg); });
  }
  ~BufferedPort() { close(); }
  BufferedPort(const BufferedPort&) = delete;
  BufferedPort& operator=(const BufferedPort&) = delete;

  void open(const std::string& name, const PortOptions& opts = {}) {
    {
      std::lock_guard<std::mutex> lk(m_);
      closing_ = false;
    }
    core_.open(name, opts);
  }
  void close() {
    {
      std::lock_guard<std::mutex> lk(m_);
      closing_ = true;
      cv_.notify_all();
    }
    core_.close();
    if (callback_thread_.joinable()) callback_thread_.join();
  }
  bool isOpen() const { return core_.isOpen(); }
  const std::string& name() const { return core_.name(); }
  PortCore& core() { return core_; }
  bool addOutput(const std::string& target, std::optional<Carrier> c = std::nullopt,
                 std::string* why = nullptr) {
    return core_.addOutput(target, c, why);
  }
  bool addOutput(const Contact& c, Carrier carrier = Carrier::tcp, std::string* why = nullptr) {
    return core_.addOutput(c, carrier, why);
  }

  // ---- writing
  T& prepare() { return prepared_; }  // reused between writes: clear it before filling
  // A Stamp or any Portable with a text form (envelope.h) for the next writes.
  void setEnvelope(const Stamp& s) { envelope_.set(s); }  // also setEnvelope({seq, time})
  template <Portable E>
  void setEnvelope(const E& e) {
    envelope_.set(e);
  }
  void clearEnvelope() { envelope_.clear(); }  // the next writes go without one
  void setAutoStamp(bool on) { envelope_.setAutoStamp(on); }
  // Returns at once; strict first waits for the previous write on every output. A value YARP's
  // readers refuse (an empty Vector, Matrix or PointCloud) is not sent, with a warning.
  void write(bool strict = false) {
    if (refused_by_yarp_readers(prepared_)) {
      log_warn(name() + ": empty message not sent (YARP's readers refuse a zero-length vector)");
      return;
    }
    // The wire buffer is reused once no output still holds it (no allocation per message).
    if (!wire_ || wire_.use_count() != 1) wire_ = std::make_shared<std::string>();
    std::atomic_thread_fence(std::memory_order_acquire);  // after the last holder's release
    wire_->clear();
    write_wire(prepared_, *wire_, core_.options().dialect);
    core_.writeBackground(wire_, nextEnvelope(), strict);
  }
  void writeStrict() { write(true); }
  void waitForWrite() { core_.waitForWrites(); }

  // ---- reading
  void setStrict(bool strict = true) {
    std::lock_guard<std::mutex> lk(m_);
    strict_ = strict;
  }
  // The next message (newest one unless strict); nullptr if !wait and none is waiting, or
  // when interrupted/closed. The object stays valid until the next read().
  T* read(bool wait = true) {
    std::unique_lock<std::mutex> lk(m_);
    if (wait) cv_.wait(lk, [&] { return !queue_.empty() || closing_ || interrupted_; });
    interrupted_ = false;
    if (queue_.empty()) return nullptr;
    current_ = std::move(queue_.front());
    queue_.pop_front();
    cv_.notify_all();  // room for a strict writer waiting on the bound
    return &current_->value;
  }
  std::size_t getPendingReads() {
    std::lock_guard<std::mutex> lk(m_);
    return queue_.size();
  }
  // The envelope of the message read last, as a Stamp, a Bottle or any Portable (false if it
  // had none or it does not read as E).
  template <Portable E>
  bool getEnvelope(E& e) const {
    return current_ && envelope_from_text(current_->envelope, e);
  }
  void interrupt() {
    std::lock_guard<std::mutex> lk(m_);
    interrupted_ = true;
    cv_.notify_all();
  }
  // Delivers each message to `cb` from a dedicated thread (newest only unless strict).
  void useCallback(std::function<void(T&)> cb) {
    callback_ = std::move(cb);
    callback_thread_ = std::thread([this] {
      for (;;) {
        T* v = read(true);
        if (v == nullptr) {
          std::lock_guard<std::mutex> lk(m_);
          if (closing_) return;
          continue;
        }
        callback_(*v);
      }
    });
  }

 private:
  struct Item {
    T value;
    std::string envelope;
  };

  std::string nextEnvelope() { return envelope_.next(); }

  void onMessage(Message& msg) {
    Item item;
    try {
      BottleLimits limits;
      limits.max_bytes = core_.options().max_message_bytes;
      read_wire(item.value, msg.object, core_.options().dialect, limits);
    } catch (const std::exception& e) {
      log_warn(core_.name() + ": message from " + msg.sender + " ignored: " + e.what());
      return;
    }
    item.envelope = std::move(msg.envelope);
    std::unique_lock<std::mutex> lk(m_);
    if (strict_) {
      cv_.wait(lk, [&] { return queue_.size() < core_.options().max_pending || closing_; });
      if (closing_) return;
    } else {
      queue_.clear();  // latest wins
    }
    queue_.push_back(std::move(item));
    cv_.notify_all();
  }

  PortCore core_;
  T prepared_{};
  std::shared_ptr<std::string> wire_;
  OutgoingEnvelope envelope_;
  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Item> queue_;
  std::optional<Item> current_;
  bool strict_ = false;
  bool closing_ = false;
  bool interrupted_ = false;
  std::function<void(T&)> callback_;
  std::thread callback_thread_;
};

}  // namespace vtloc::ports
