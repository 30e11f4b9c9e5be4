#include "registration_keeper.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace vtloc::ports {

class KeptRegistration {
 public:
  explicit KeptRegistration(std::function<void()> check) : check_(std::move(check)) {}
  void run() {
    std::lock_guard<std::mutex> lock(m_);
    if (alive_) check_();
  }
  void end() {
    std::lock_guard<std::mutex> lock(m_);  // waits for a check in progress
    alive_ = false;
  }

 private:
  std::mutex m_;
  bool alive_ = true;
  std::function<void()> check_;
};

struct RegistrationKeeper::State {
  std::mutex m;
  std::condition_variable cv;
  std::vector<Handle> entries;
  std::chrono::milliseconds period{2000};
  std::thread thread;
  // Each thread has its own stop flag: a thread being joined after the last release must not be
  // revived by a keep() that starts the next one.
  std::shared_ptr<bool> stop;
};

RegistrationKeeper::RegistrationKeeper() : state_(std::make_shared<State>()) {}

RegistrationKeeper& RegistrationKeeper::instance() {
  static RegistrationKeeper keeper;
  return keeper;
}

RegistrationKeeper::Handle RegistrationKeeper::keep(std::function<void()> check) {
  auto entry = std::make_shared<KeptRegistration>(std::move(check));
  State& s = *state_;
  std::lock_guard<std::mutex> lock(s.m);
  s.entries.push_back(entry);
  if (!s.stop) {
    auto stop = std::make_shared<bool>(false);
    s.stop = stop;
    s.thread = std::thread([state = state_, stop] {
      std::unique_lock<std::mutex> lk(state->m);
      for (;;) {
        state->cv.wait_for(lk, state->period, [&] { return *stop; });
        if (*stop) return;
        const std::vector<Handle> entries = state->entries;
        lk.unlock();
        for (const Handle& e : entries) e->run();
        lk.lock();
      }
    });
  }
  return entry;
}

void RegistrationKeeper::release(Handle& handle) {
  if (!handle) return;
  handle->end();
  State& s = *state_;
  std::thread finished;
  {
    std::lock_guard<std::mutex> lock(s.m);
    s.entries.erase(std::remove(s.entries.begin(), s.entries.end(), handle), s.entries.end());
    if (s.entries.empty() && s.stop) {
      *s.stop = true;
      s.stop.reset();
      finished = std::move(s.thread);
    }
  }
  s.cv.notify_all();
  handle.reset();
  // The thread may be in another entry's check; it returns at its next look at the flag.
  if (finished.joinable()) {
    if (finished.get_id() == std::this_thread::get_id()) {
      finished.detach();  // a check that closed a port: the thread ends by itself
    } else {
      finished.join();
    }
  }
}

void RegistrationKeeper::set_period(std::chrono::milliseconds period) {
  std::lock_guard<std::mutex> lock(state_->m);
  state_->period = period;
}

std::chrono::milliseconds RegistrationKeeper::period() const {
  std::lock_guard<std::mutex> lock(state_->m);
  return state_->period;
}

}  // namespace vtloc::ports
