#pragma once
// The processes a node server started, by tag (yarprun's alias): start, signal, list, reap.
// Thread-safe (RPC connections and the module's loop use it at once). At most `max` processes
// at a time, so that peers cannot make the server fork without bound. Every process is forked
// by one long-lived thread of the table: a child's parent-death signal fires when the thread
// that forked it ends, and an RPC connection's thread ends with the connection.
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/child_process.h"

namespace vtloc::run_server {

struct StartResult {
  long pid = -1;    // > 0 when started
  std::string why;  // the reason when not started
};

class ProcessTable {
 public:
  explicit ProcessTable(std::size_t max);
  ~ProcessTable();  // SIGKILL to what still runs (ChildProcess)
  ProcessTable(const ProcessTable&) = delete;
  ProcessTable& operator=(const ProcessTable&) = delete;

  StartResult start(const std::string& tag, const std::string& command, const std::string& workdir,
                    const std::string& environment);
  // Sends `sig` to every running process with this tag; false when there is none.
  bool signal(const std::string& tag, int sig);
  void signal_all(int sig);
  bool is_running(const std::string& tag);
  // One ((pid N) (tag T) (status running|zombie) (cmd C) (env E)) per process, as Run's ps.
  ports::Bottle ps();
  // Forgets the processes that ended; returns one line per ended process for the log.
  std::vector<std::string> reap();
  std::size_t running();

 private:
  struct Entry {
    std::string tag, command, environment;
    std::unique_ptr<ports::ChildProcess> process;
  };
  // Runs `job` on the forking thread and returns when it is done.
  void on_forking_thread(const std::function<void()>& job);

  std::size_t max_;
  std::mutex mutex_;
  std::vector<Entry> entries_;
  std::mutex jobs_mutex_;
  std::condition_variable jobs_cv_;
  std::deque<std::function<void()>*> jobs_;
  bool closing_ = false;
  std::thread forking_thread_;
};

}  // namespace vtloc::run_server
