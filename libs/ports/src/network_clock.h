#pragma once
// The clock port behind Time::useNetworkClock: an input port whose every message (int32 sec)
// (int32 nsec) sets the time, and a condition variable on which delays wait for it.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>

#include "vtloc/ports/port.h"

namespace vtloc::ports {

class NetworkClock {
 public:
  NetworkClock(const std::string& clock, const std::string& local);
  ~NetworkClock();
  NetworkClock(const NetworkClock&) = delete;
  NetworkClock& operator=(const NetworkClock&) = delete;

  double now() const;
  bool valid() const;
  bool wait_until(double t, const std::function<bool()>& stop);
  void wake_all();
  const std::string& source() const { return source_; }

 private:
  void on_tick(const Message& msg);

  std::string source_;
  Port port_;
  mutable std::mutex mutex_;
  std::condition_variable ticked_;
  double time_ = 0.0;
  bool valid_ = false;
  bool closing_ = false;
};

}  // namespace vtloc::ports
