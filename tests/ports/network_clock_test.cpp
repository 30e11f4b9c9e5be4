// The network clock (YARP_CLOCK): Time::now(), delays and RFModule periods follow the time a
// clock port publishes, (int32 sec) (int32 nsec) as YARP's NetworkClock reads it, through a
// persistent connection made by the name server (so a clock that starts later is followed).
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <thread>

#include "vtloc/ports/buffered_port.h"
#include "vtloc/ports/name_config.h"
#include "vtloc/ports/name_server.h"
#include "vtloc/ports/rf_module.h"
#include "vtloc/ports/time.h"

using namespace vtloc::ports;
using namespace std::chrono_literals;

namespace {

class NetworkClockTest : public ::testing::Test {
 protected:
  void SetUp() override {
    home_ = std::filesystem::temp_directory_path() /
            ("vtloc_clock_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(home_);
    ::setenv("YARP_CONFIG_HOME", home_.c_str(), 1);
    ::unsetenv("YARP_NAMESPACE");
    NameServerOptions o;
    o.port = 0;
    server_ = std::make_unique<NameServer>(o);
    server_->start();
    write_name_server_file(name_server_file(), server_->address());
  }
  void TearDown() override {
    Time::useSystemClock();
    clock_.close();
    server_.reset();
    std::filesystem::remove_all(home_);
  }
  void open_clock() { clock_.open("/sim/clock:o"); }
  void tick(double t) {
    auto& b = clock_.prepare();
    b.clear();
    const double whole = std::floor(t);
    b.addInt32(static_cast<std::int32_t>(whole));
    b.addInt32(static_cast<std::int32_t>(std::lround((t - whole) * 1e9)));
    clock_.writeStrict();
    clock_.waitForWrite();
  }
  // Ticks `t` until the clock shows it (the persistent connection may still be on its way).
  bool tick_until_seen(double t, std::chrono::milliseconds limit = 5000ms) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      tick(t);
      for (int i = 0; i < 10; ++i) {
        if (Time::now() == t) return true;
        std::this_thread::sleep_for(2ms);
      }
    }
    return false;
  }

  std::filesystem::path home_;
  std::unique_ptr<NameServer> server_;
  BufferedPort<Bottle> clock_;
};

}  // namespace

TEST_F(NetworkClockTest, NowIsTheTimeTheClockPortPublished) {
  open_clock();
  EXPECT_TRUE(Time::isSystemClock());
  EXPECT_GT(Time::now(), 1e9);  // the system clock: seconds since the epoch
  Time::useNetworkClock("/sim/clock:o", "/test/clock:i");
  EXPECT_TRUE(Time::isNetworkClock());
  EXPECT_FALSE(Time::isValid());
  ASSERT_TRUE(tick_until_seen(5.25));
  EXPECT_TRUE(Time::isValid());
  ASSERT_TRUE(tick_until_seen(7.000000001));
  // Anything but (sec nsec) is ignored: the time stays.
  clock_.prepare() = Bottle::fromString("tick tock");
  clock_.writeStrict();
  clock_.waitForWrite();
  std::this_thread::sleep_for(50ms);
  EXPECT_EQ(Time::now(), 7.000000001);
  Time::useSystemClock();
  EXPECT_GT(Time::now(), 1e9);
}

TEST_F(NetworkClockTest, AClockThatStartsLaterIsFollowed) {
  Time::useNetworkClock("/sim/clock:o", "/test/clock:i");  // nothing registered yet
  open_clock();  // announced: the name server makes the subscribed connection
  ASSERT_TRUE(tick_until_seen(3.5));
}

TEST_F(NetworkClockTest, DelayWaitsForTheClockNotTheWall) {
  open_clock();
  Time::useNetworkClock("/sim/clock:o", "/test/clock:i");
  ASSERT_TRUE(tick_until_seen(10.0));
  std::atomic<bool> done{false};
  std::thread t([&] {
    Time::delay(1.0);
    done = true;
  });
  std::this_thread::sleep_for(300ms);  // wall time passes, the clock does not
  tick(10.5);
  std::this_thread::sleep_for(300ms);
  EXPECT_FALSE(done.load());
  tick(11.0);
  for (int i = 0; i < 200 && !done; ++i) std::this_thread::sleep_for(5ms);
  EXPECT_TRUE(done.load());
  t.join();
}

TEST_F(NetworkClockTest, DelayUntilStopsOnRequest) {
  open_clock();
  Time::useNetworkClock("/sim/clock:o", "/test/clock:i");
  ASSERT_TRUE(tick_until_seen(1.0));
  std::atomic<bool> stop{false};
  std::atomic<int> result{-1};
  std::thread t([&] { result = Time::delayUntil(100.0, [&] { return stop.load(); }) ? 1 : 0; });
  std::this_thread::sleep_for(50ms);
  stop = true;
  Time::wakeWaiters();
  t.join();
  EXPECT_EQ(result.load(), 0);
}

namespace {
class CountingModule : public RFModule {
 public:
  double getPeriod() override { return 0.1; }
  bool updateModule() override {
    std::lock_guard<std::mutex> lock(mutex);
    times.push_back(Time::now());
    return true;
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(mutex);
    return times.size();
  }
  std::mutex mutex;
  std::vector<double> times;
};
}  // namespace

TEST_F(NetworkClockTest, RFModulePeriodIsInClockSeconds) {
  open_clock();
  Time::useNetworkClock("/sim/clock:o", "/test/clock:i");
  ASSERT_TRUE(tick_until_seen(0.0));
  CountingModule m;
  std::thread loop([&] { m.runModule(); });
  // One simulated second at 100 ticks, as fast as the clock port goes (far faster than real
  // time): the module runs every 0.1 clock seconds whatever the wall clock does.
  for (int k = 1; k <= 100; ++k) {
    tick(k * 0.01);
    std::this_thread::sleep_for(1ms);
  }
  std::this_thread::sleep_for(50ms);  // the last wake-up is handled
  const std::size_t after_one_second = m.count();
  std::this_thread::sleep_for(300ms);  // the clock stands still: no more updates
  EXPECT_EQ(m.count(), after_one_second);
  m.stopModule();  // ends the wait for a clock that no longer advances
  loop.join();
  // 0, 0.1, ..., 1.0 (a late wake-up reads a later time but keeps the schedule).
  EXPECT_GE(after_one_second, 10u);
  EXPECT_LE(after_one_second, 11u);
  for (std::size_t i = 1; i < m.times.size(); ++i) EXPECT_GE(m.times[i], 0.1 * i - 1e-9) << i;
}

TEST_F(NetworkClockTest, YarpClockEnvironmentSelectsTheClock) {
  open_clock();
  ::setenv("YARP_CLOCK", "/sim/clock:o", 1);
  std::atomic<bool> ready{false};
  std::thread ticker([&] {
    while (!ready) {
      tick(42.0);
      std::this_thread::sleep_for(5ms);
    }
  });
  const bool network = Time::useClockFromEnvironment();  // waits for the first time
  ready = true;
  ticker.join();
  ::unsetenv("YARP_CLOCK");
  EXPECT_TRUE(network);
  EXPECT_EQ(Time::now(), 42.0);
  Time::useSystemClock();
  EXPECT_FALSE(Time::useClockFromEnvironment());  // unset: the system clock
  EXPECT_TRUE(Time::isSystemClock());
}
