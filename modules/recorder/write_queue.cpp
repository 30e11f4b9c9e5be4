#include "write_queue.h"

namespace vtloc::recorder {

WriteQueue::WriteQueue(std::size_t max_bytes,
                       std::function<void(const RecordedPort&, const std::string&)> on_skipped)
    : max_bytes_(max_bytes), on_skipped_(std::move(on_skipped)), thread_([this] { run(); }) {}

WriteQueue::~WriteQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  cv_.notify_all();
  thread_.join();  // run() writes what is queued before it returns
}

bool WriteQueue::push(std::shared_ptr<RecordedPort> port, Arrival&& a) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::size_t size = a.object.size() + a.envelope.size();
  if (bytes_ + size > max_bytes_) {
    ++dropped_;
    return false;
  }
  bytes_ += size;
  ++pushed_;
  items_.push_back({std::move(port), std::move(a)});
  cv_.notify_all();
  return true;
}

void WriteQueue::drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  const std::uint64_t target = pushed_;
  cv_.wait(lock, [&] { return written_ >= target; });
}

std::uint64_t WriteQueue::dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

std::size_t WriteQueue::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return items_.size();
}

void WriteQueue::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [&] { return stopping_ || !items_.empty(); });
    if (items_.empty()) return;  // stopping, and everything is written
    Item item = std::move(items_.front());
    items_.pop_front();
    lock.unlock();
    const std::string why = item.port->write(item.arrival);
    if (!why.empty()) on_skipped_(*item.port, why);
    lock.lock();
    bytes_ -= item.arrival.object.size() + item.arrival.envelope.size();
    ++written_;
    cv_.notify_all();
  }
}

}  // namespace vtloc::recorder
