// RFModule life cycle: stop paths, configure failure, RPC replies, the schedule, and signals in
// forked children (exit status and whether close() ran, observed through files and pipes).
#include "vtloc/ports/rf_module.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <functional>
#include <thread>

#include "temp_dir.h"
#include "vtloc/ports/ini_error.h"

namespace vp = vtloc::ports;
using Clock = std::chrono::steady_clock;

namespace {

class Counting : public vp::RFModule {
 public:
  int stop_at = -1;  // stopModule() from inside updateModule at this count
  int fail_at = -1;  // updateModule returns false at this count
  bool configure_result = true;
  double period = 0.001;
  std::atomic<int> updates{0};
  std::atomic<int> interrupts{0};
  std::atomic<int> closes{0};

  bool configure(vp::ResourceFinder&) override { return configure_result; }
  double getPeriod() override { return period; }
  bool updateModule() override {
    const int n = ++updates;
    if (n == fail_at) return false;
    if (n == stop_at) stopModule();
    return true;
  }
  bool interruptModule() override {
    ++interrupts;
    return true;
  }
  bool close() override {
    ++closes;
    return true;
  }
};

}  // namespace

TEST(RFModule, StopModuleFromUpdateEndsTheLoop) {
  Counting m;
  m.stop_at = 5;
  vp::ResourceFinder rf;
  EXPECT_EQ(m.runModule(rf), 0);
  EXPECT_EQ(m.updates.load(), 5);
  EXPECT_EQ(m.interrupts.load(), 1);
  EXPECT_EQ(m.closes.load(), 1);
}

TEST(RFModule, UpdateReturningFalseEndsTheLoopAndCloses) {
  Counting m;
  m.fail_at = 3;
  vp::ResourceFinder rf;
  EXPECT_EQ(m.runModule(rf), 0);
  EXPECT_EQ(m.updates.load(), 3);
  EXPECT_EQ(m.interrupts.load(), 0);
  EXPECT_EQ(m.closes.load(), 1);
}

TEST(RFModule, ConfigureFailureReturnsNonZeroWithoutClose) {
  Counting m;
  m.configure_result = false;
  vp::ResourceFinder rf;
  EXPECT_EQ(m.runModule(rf), 1);
  EXPECT_EQ(m.updates.load(), 0);
  EXPECT_EQ(m.closes.load(), 0);

  struct Throwing : Counting {
    bool configure(vp::ResourceFinder&) override {
      throw vp::ConfigError("m.ini", 3, "unknown key 'x'");
    }
  } t;
  EXPECT_EQ(t.runModule(rf), 1);
  EXPECT_EQ(t.closes.load(), 0);
}

TEST(RFModule, StopFromAnotherThreadWakesALongSleep) {
  Counting m;
  m.period = 3600.0;  // without the wake-up the test would time out
  std::thread stopper([&] {
    while (m.updates.load() == 0) std::this_thread::yield();
    m.stopModule(true);  // waits until runModule has returned
    EXPECT_EQ(m.closes.load(), 1);
  });
  vp::ResourceFinder rf;
  EXPECT_EQ(m.runModule(rf), 0);
  stopper.join();
  EXPECT_EQ(m.updates.load(), 1);
}

TEST(RFModule, ScheduleHasNoDriftAndNoCatchUpBurst) {
  const Clock::time_point t0{};
  const auto ms = [](int n) { return std::chrono::milliseconds(n); };
  // On time: deadlines are t0 + k * period exactly, however late within the period we woke.
  auto d = t0;
  for (int k = 1; k <= 1000; ++k) d = vp::RFModule::nextDeadline(d, 0.01, d + ms(7));
  EXPECT_EQ(d, t0 + ms(10000));
  // Overrun: the next deadline is "now", not a burst of missed ones.
  EXPECT_EQ(vp::RFModule::nextDeadline(t0, 0.01, t0 + ms(35)), t0 + ms(35));
  // Period 0 or invalid: run again at once.
  EXPECT_EQ(vp::RFModule::nextDeadline(t0, 0.0, t0 + ms(1)), t0 + ms(1));
  EXPECT_EQ(vp::RFModule::nextDeadline(t0, -1.0, t0), t0);
  EXPECT_EQ(vp::RFModule::nextDeadline(t0, std::nan(""), t0), t0);
}

TEST(RFModule, BasicRespondAndTheRpcHandler) {
  Counting m;
  const auto handle = [&m](const vp::Bottle& c, vp::Bottle& r) { return m.handleRpc(c, r); };
  vp::Bottle reply;
  // Anything unknown: the stock reply is doubled (respond() = basicRespond(), then fallback).
  EXPECT_TRUE(handle(vp::Bottle("hello"), reply));
  EXPECT_EQ(reply.toString(), "\"command not recognized\" \"command not recognized\"");
  EXPECT_FALSE(m.isStopping());
  reply.clear();
  EXPECT_TRUE(handle(vp::Bottle("byebye"), reply));  // only exactly "bye" (a 3-letter vocab)
  EXPECT_FALSE(m.isStopping());
  for (const char* word : {"quit", "quitting", "exit", "bye", "[quit]"}) {
    Counting q;
    vp::Bottle r;
    EXPECT_TRUE(q.handleRpc(vp::Bottle(word), r)) << word;
    EXPECT_EQ(r.toString(), "[bye]") << word;
    EXPECT_TRUE(q.isStopping()) << word;
    EXPECT_EQ(q.interrupts.load(), 1) << word;
  }
  // A module's own respond(); an empty reply is not to be sent.
  struct Pinger : Counting {
    bool respond(const vp::Bottle& cmd, vp::Bottle& reply) override {
      if (cmd.get(0).asString() == "ping") {
        reply.addString("pong");
        return true;
      }
      if (cmd.get(0).asString() == "silent") return true;
      if (cmd.get(0).asString() == "boom") throw std::runtime_error("exploded");
      return false;
    }
  } p;
  vp::Bottle r;
  EXPECT_TRUE(p.handleRpc(vp::Bottle("ping"), r));
  EXPECT_EQ(r.toString(), "pong");
  r.clear();
  EXPECT_FALSE(p.handleRpc(vp::Bottle("silent"), r));
  r.clear();
  EXPECT_TRUE(p.handleRpc(vp::Bottle("other"), r));
  EXPECT_EQ(r.toString(), "\"command not recognized\"");
  r.clear();
  EXPECT_TRUE(p.handleRpc(vp::Bottle("boom"), r));
  EXPECT_EQ(r.toString(), "[fail] exploded");
}

TEST(RFModule, Names) {
  Counting m;
  m.setName("localizer");
  EXPECT_EQ(m.getName(), "/localizer");
  EXPECT_EQ(m.getName("rpc"), "/localizer/rpc");
  EXPECT_EQ(m.getName("/cloud:i"), "/localizer/cloud:i");
}

namespace {

// Runs `child` in a forked process and returns its wait status.
template <class F>
int in_child(F&& child) {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(child());
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// Writes what close() and interruptModule() did, so the parent can see it after exit.
class Recording : public vp::RFModule {
 public:
  Recording(std::string file, int notify_fd) : file_(std::move(file)), fd_(notify_fd) {}
  bool block = false;  // updateModule never returns (a stuck module)
  int raise_at = -1;   // raise SIGTERM at itself from updateModule at this count
  double getPeriod() override { return 0.001; }
  bool updateModule() override {
    if (++updates_ == raise_at) ::raise(SIGTERM);
    if (updates_ == 1) notify('u');
    while (block) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return true;
  }
  bool interruptModule() override {
    notify('i');
    return true;
  }
  bool close() override {
    std::ofstream(file_) << "closed after " << updates_;
    return true;
  }

 private:
  void notify(char c) {
    if (fd_ >= 0) (void)!::write(fd_, &c, 1);
  }
  std::string file_;
  int fd_;
  int updates_ = 0;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

char read_byte(int fd) {
  char c = 0;
  return ::read(fd, &c, 1) == 1 ? c : '\0';
}

}  // namespace

TEST(RFModuleSignals, SigtermRaisedByTheModuleStopsItGracefully) {
  TempDir dir;
  const std::string marker = (dir.path() / "closed.txt").string();
  const int status = in_child([&] {
    Recording m(marker, -1);
    m.raise_at = 4;
    vp::ResourceFinder rf;
    return m.runModule(rf);
  });
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const std::string closed = slurp(marker);
  EXPECT_EQ(closed.rfind("closed after ", 0), 0u) << closed;
}

TEST(RFModuleSignals, SigintFromOutsideStopsABlockedSleep) {
  TempDir dir;
  const std::string marker = (dir.path() / "closed.txt").string();
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    struct Slow : Recording {
      using Recording::Recording;
      double getPeriod() override { return 3600.0; }
    } m(marker, fds[1]);
    vp::ResourceFinder rf;
    ::_exit(m.runModule(rf));
  }
  ::close(fds[1]);
  EXPECT_EQ(read_byte(fds[0]), 'u');  // the module is running, its handler installed
  ::kill(pid, SIGINT);
  EXPECT_EQ(read_byte(fds[0]), 'i');
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(fds[0]);
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_EQ(slurp(marker), "closed after 1");
}

TEST(RFModuleSignals, SecondSignalForcesExit) {
  TempDir dir;
  const std::string marker = (dir.path() / "closed.txt").string();
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    Recording m(marker, fds[1]);
    m.block = true;  // ignores interruptModule(): only a forced exit ends it
    vp::ResourceFinder rf;
    ::_exit(m.runModule(rf));
  }
  ::close(fds[1]);
  EXPECT_EQ(read_byte(fds[0]), 'u');
  ::kill(pid, SIGTERM);
  EXPECT_EQ(read_byte(fds[0]), 'i');  // the first signal was handled gracefully
  ::kill(pid, SIGTERM);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(fds[0]);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
  EXPECT_FALSE(std::filesystem::exists(marker));  // close() never ran
}

TEST(RFModuleSignals, HandlersAreRestoredAfterRunModule) {
  struct sigaction before {};
  ::sigaction(SIGTERM, nullptr, &before);
  Counting m;
  m.stop_at = 1;
  vp::ResourceFinder rf;
  EXPECT_EQ(m.runModule(rf), 0);
  struct sigaction after {};
  ::sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(before.sa_handler, after.sa_handler);
}

TEST(RFModule, AttachInstallsTheHandlerOnAServer) {
  struct FakeServer {  // the part of RpcServer that attach() uses
    std::function<void(const vp::Bottle&, vp::Bottle&)> handler;
    void setHandler(std::function<void(const vp::Bottle&, vp::Bottle&)> h) {
      handler = std::move(h);
    }
    vp::TextReplies text = vp::TextReplies::as_is;
    void setTextReplies(vp::TextReplies t) { text = t; }
  } server;
  Counting m;
  m.attach(server);
  ASSERT_TRUE(server.handler);
  EXPECT_EQ(server.text, vp::TextReplies::rfmodule);  // text replies as YARP's RFModule writes
  vp::Bottle reply;
  server.handler(vp::Bottle("quit"), reply);
  EXPECT_EQ(reply.toString(), "[bye]");
  EXPECT_TRUE(m.isStopping());
}

TEST(RFModule, RunModuleMainExplainsBadInputInOneLine) {
  {
    Counting m;
    vp::ResourceFinder rf;
    // (A word before the first --option is ignored and warned, as in YARP.)
    const char* argv[] = {"/usr/bin/vtloc-x", "--a::", "1"};
    testing::internal::CaptureStderr();
    EXPECT_EQ(vp::run_module_main(m, rf, 3, argv), 1);
    EXPECT_EQ(testing::internal::GetCapturedStderr(),
              "vtloc-x: <command line>: argument 1: empty key name\n");
    EXPECT_EQ(m.updates.load(), 0);
  }
  {
    Counting m;
    vp::ResourceFinder rf;
    const char* argv[] = {"vtloc-x", "--from", "/nonexistent/vtloc/x.ini"};
    testing::internal::CaptureStderr();
    EXPECT_EQ(vp::run_module_main(m, rf, 3, argv), 1);
    EXPECT_EQ(
        testing::internal::GetCapturedStderr(),
        "vtloc-x: <command line>: cannot find config file '/nonexistent/vtloc/x.ini'; searched: " +
            [&] {
              std::string dirs;
              for (const auto& d : rf.searchPath()) {
                if (!dirs.empty()) dirs += ' ';  // += only: GCC 12 -Wrestrict
                dirs += d.string();
              }
              return dirs;
            }() +
            "\n");
  }
  {
    Counting m;
    vp::ResourceFinder rf;
    const char* argv[] = {"vtloc-x", "--help"};
    testing::internal::CaptureStdout();
    EXPECT_EQ(vp::run_module_main(m, rf, 2, argv, "usage: vtloc-x [--from FILE]"), 0);
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "usage: vtloc-x [--from FILE]\n");
    EXPECT_EQ(m.updates.load(), 0);
  }
  {
    Counting m;
    m.stop_at = 2;
    vp::ResourceFinder rf;
    const char* argv[] = {"vtloc-x", "--period", "0.5"};
    EXPECT_EQ(vp::run_module_main(m, rf, 3, argv), 0);
    EXPECT_EQ(m.updates.load(), 2);
    EXPECT_DOUBLE_EQ(rf.getDouble("period", 0), 0.5);
  }
}

TEST(RFModuleSignals, SignalsDuringAStuckCloseForceTheExitOnTheSecond) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    struct StuckClose : vp::RFModule {
      int fd;
      explicit StuckClose(int f) : fd(f) {}
      bool updateModule() override { return false; }  // straight to close()
      bool interruptModule() override { return ::write(fd, "i", 1) == 1; }
      bool close() override {
        (void)!::write(fd, "c", 1);
        for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    } m(fds[1]);
    vp::ResourceFinder rf;
    ::_exit(m.runModule(rf));
  }
  ::close(fds[1]);
  EXPECT_EQ(read_byte(fds[0]), 'c');
  ::kill(pid, SIGTERM);  // first: handled (stopModule -> interruptModule), close goes on
  EXPECT_EQ(read_byte(fds[0]), 'i');
  ::kill(pid, SIGTERM);  // second: forced
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(fds[0]);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGTERM);
}
