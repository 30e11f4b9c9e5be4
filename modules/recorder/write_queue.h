#pragma once
// The recorder's queue between its ports and the disk (the dumper's DumpQueue and DumpThread):
// arrivals are queued by the ports' connection threads and written, in arrival order, by one
// writer thread. Bounded in bytes: an arrival beyond the bound is dropped and counted.
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "recorded_port.h"

namespace vtloc::recorder {

class WriteQueue {
 public:
  /// `on_skipped` hears about an arrival that did not decode (called in the writer thread).
  WriteQueue(std::size_t max_bytes,
             std::function<void(const RecordedPort&, const std::string&)> on_skipped);
  ~WriteQueue();

  /// False (and counted) when the queue is full.
  bool push(std::shared_ptr<RecordedPort> port, Arrival&& a);
  /// Returns once everything queued before the call is written.
  void drain();

  std::uint64_t dropped() const;
  std::size_t pending() const;

 private:
  void run();
  struct Item {
    std::shared_ptr<RecordedPort> port;
    Arrival arrival;
  };
  std::size_t max_bytes_;
  std::function<void(const RecordedPort&, const std::string&)> on_skipped_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> items_;
  std::size_t bytes_ = 0;
  std::uint64_t pushed_ = 0, written_ = 0, dropped_ = 0;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace vtloc::recorder
