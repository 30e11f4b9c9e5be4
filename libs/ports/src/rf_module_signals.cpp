#include "rf_module_signals.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>

#include "vtloc/ports/rf_module.h"

namespace vtloc::ports {
namespace {

std::atomic<RFModule*> g_owner{nullptr};
std::atomic<int> g_signals{0};
int g_pipe[2] = {-1, -1};
struct sigaction g_old_int;
struct sigaction g_old_term;

constexpr char kSignalled = 's';
constexpr char kQuit = 'q';

static_assert(std::atomic<int>::is_always_lock_free,
              "the signal handler needs a lock-free counter");

extern "C" void on_stop_signal(int sig) {
  const int saved_errno = errno;
  if (g_signals.fetch_add(1) >= 1) {
    // Second signal: the graceful stop is taking too long; die the way the signal says.
    static const char msg[] = "RFModule: second signal, exiting now\n";
    ssize_t ignored = ::write(STDERR_FILENO, msg, sizeof msg - 1);
    (void)ignored;
    ::signal(sig, SIG_DFL);
    sigset_t self;  // the signal is blocked while its handler runs: unblock, then re-raise
    sigemptyset(&self);
    sigaddset(&self, sig);
    ::pthread_sigmask(SIG_UNBLOCK, &self, nullptr);
    ::raise(sig);
    ::_exit(128 + sig);  // only if the default action was somehow blocked
  }
  const char c = kSignalled;
  ssize_t ignored = ::write(g_pipe[1], &c, 1);
  (void)ignored;
  errno = saved_errno;
}

}  // namespace

SignalStopper::SignalStopper(RFModule* module) {
  RFModule* expected = nullptr;
  if (!g_owner.compare_exchange_strong(expected, module)) return;
  if (::pipe2(g_pipe, O_CLOEXEC) != 0) {
    std::perror("RFModule: pipe2 (signals will not stop the module)");
    g_owner.store(nullptr);
    return;
  }
  ::fcntl(g_pipe[1], F_SETFL, O_NONBLOCK);  // the handler must never block
  owner_ = true;
  g_signals.store(0);
  watcher_ = std::thread([module] {
    char c = 0;
    for (;;) {
      const ssize_t n = ::read(g_pipe[0], &c, 1);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0 || c == kQuit) return;
      module->stopModule(false);
    }
  });
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
}

SignalStopper::~SignalStopper() {
  if (!owner_) return;
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
  const char c = kQuit;
  while (::write(g_pipe[1], &c, 1) < 0 && errno == EINTR) {
  }
  watcher_.join();
  ::close(g_pipe[0]);
  ::close(g_pipe[1]);
  g_pipe[0] = g_pipe[1] = -1;
  g_owner.store(nullptr);
}

}  // namespace vtloc::ports
