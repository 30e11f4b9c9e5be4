#include "vtloc/ports/port.h"

#include <chrono>

namespace vtloc::ports {

Port::Port() {
  core_.setHandler([this](Message& msg, Bottle* reply) { onMessage(msg, reply); });
}

Port::~Port() { close(); }

void Port::open(const std::string& name, const PortOptions& opts) {
  {
    std::lock_guard<std::mutex> lk(m_);
    closing_ = false;
    interrupted_ = false;
  }
  core_.open(name, opts);
}

void Port::close() {
  {
    std::lock_guard<std::mutex> lk(m_);
    closing_ = true;
    cv_.notify_all();
  }
  core_.close();
}

void Port::interrupt() {
  std::lock_guard<std::mutex> lk(m_);
  interrupted_ = true;
  cv_.notify_all();
}

std::string Port::lastEnvelope() const {
  std::lock_guard<std::mutex> lk(m_);
  return last_envelope_;
}

void Port::onMessage(Message& msg, Bottle* reply) {
  if (callback_) {
    {
      std::lock_guard<std::mutex> lk(m_);
      last_envelope_ = msg.envelope;
    }
    callback_(msg, reply);
    return;
  }
  // Hand the message to read() and wait until it was taken (and answered, if wanted).
  std::unique_lock<std::mutex> lk(m_);
  cv_.wait(lk, [&] { return slot_ == nullptr || closing_; });
  if (closing_) return;
  slot_ = &msg;
  slot_reply_ = reply;
  taken_ = false;
  released_ = false;
  cv_.notify_all();
  cv_.wait(lk, [&] { return released_ || closing_; });
  slot_ = nullptr;
  slot_reply_ = nullptr;
  cv_.notify_all();
}

Message* Port::take(bool will_reply) {
  std::unique_lock<std::mutex> lk(m_);
  // A message read with a promise to reply but never answered gets an empty reply now.
  if (slot_ != nullptr && taken_ && !released_) {
    released_ = true;
    cv_.notify_all();
  }
  cv_.wait(lk, [&] { return (slot_ != nullptr && !taken_) || closing_ || interrupted_; });
  if (closing_ || interrupted_) {
    interrupted_ = false;
    return nullptr;
  }
  taken_ = true;
  last_envelope_ = slot_->envelope;
  (void)will_reply;
  return slot_;
}

void Port::release() {
  std::lock_guard<std::mutex> lk(m_);
  released_ = true;
  cv_.notify_all();
}

void Port::reply(const Bottle& b) {
  std::lock_guard<std::mutex> lk(m_);
  if (slot_ == nullptr || !taken_ || released_) return;
  if (slot_reply_) *slot_reply_ = b;
  released_ = true;
  cv_.notify_all();
}

}  // namespace vtloc::ports
