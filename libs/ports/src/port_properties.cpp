// The admin command [prop] (YARP's PortCore::adminBlock, handleAdminPropGetCmd / ...SetCmd):
// user-defined properties of the port, and, asked by the port's own name, what yarpmanager and
// yarpviz show of it: the port's thread, the process (pid, name and arguments as
// /proc/<pid>/cmdline gives them), the platform and the port's directions.
#include <sched.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "input_unit.h"
#include "output_unit.h"
#include "vtloc/ports/port_core.h"

namespace vtloc::ports {
namespace {

// A list (key v) per entry, the way a YARP Property is written into a Bottle (addDict).
void add_entry(Bottle& dict, const std::string& key, Value v) {
  Bottle& e = dict.addList();
  e.addString(key);
  e.add(std::move(v));
}

void add_sched(Bottle& result, long tid, pid_t of) {
  Bottle& sched = result.addList();
  sched.addString("sched");
  Bottle& d = sched.addList();
  sched_param param{};
  const int priority = sched_getparam(of, &param) == 0 ? param.sched_priority : -1;
  add_entry(d, "policy", Value::makeInt32(sched_getscheduler(of)));
  add_entry(d, "priority", Value::makeInt32(priority));
  add_entry(d, "tid", Value::makeInt32(static_cast<std::int32_t>(tid)));
}

// As SystemInfo::getProcessInfo on Linux: the first 255 bytes of the command line, the name up
// to the first blank and the arguments after it (a command line without one: all of it is the
// name and there are no arguments).
void add_process(Bottle& result) {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string cmdline((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (cmdline.size() > 255) cmdline.resize(255);
  while (!cmdline.empty() && cmdline.back() == '\0') cmdline.pop_back();
  for (char& c : cmdline)
    if (c == '\0') c = ' ';
  std::string name = cmdline, arguments;
  if (const auto blank = cmdline.find(' '); blank != std::string::npos) {
    name = cmdline.substr(0, blank);
    arguments = cmdline.substr(blank + 1);
  }
  sched_param param{};
  Bottle& proc = result.addList();
  proc.addString("process");
  Bottle& d = proc.addList();
  add_entry(d, "arguments", Value::makeString(arguments));
  add_entry(d, "name", Value::makeString(name));
  add_entry(d, "pid", Value::makeInt32(static_cast<std::int32_t>(::getpid())));
  add_entry(d, "policy", Value::makeInt32(sched_getscheduler(0)));
  add_entry(d, "priority",
            Value::makeInt32(sched_getparam(0, &param) == 0 ? param.sched_priority : -1));
}

Bottle ok_or_fail(bool ok) {
  Bottle b;
  b.addVocab32(ok ? "ok" : "fail");
  return b;
}

}  // namespace

void PortCore::addSelfDescription(Bottle& result) const {
  add_sched(result, main_tid_.load(), static_cast<pid_t>(main_tid_.load()));
  add_process(result);
  utsname uts{};
  Bottle& platform = result.addList();
  platform.addString("platform");
  Bottle& pd = platform.addList();
  add_entry(pd, "hostname", Value::makeString(contact_.host));
  add_entry(pd, "os", Value::makeString(::uname(&uts) == 0 ? uts.sysname : "unknown"));
  Bottle& port = result.addList();
  port.addString("port");
  Bottle& d = port.addList();
  add_entry(d, "is_input", Value::makeInt32(1));  // every vtloc port accepts inputs
  add_entry(d, "is_output", Value::makeInt32(opts_.allow_outputs ? 1 : 0));
  add_entry(d, "is_rpc", Value::makeInt32(!opts_.allow_outputs || opts_.max_outputs == 1));
  add_entry(d, "type", Value::makeString(""));
}

// The connection to or from `peer`: its thread (an input's serving thread; -1 for an output,
// which has none of its own) and its type of service (not set by vtloc: 0).
bool PortCore::addConnectionDescription(Bottle& result, const std::string& peer) const {
  long tid = 0;
  bool found = false;
  {
    std::lock_guard<std::mutex> lk(inputs_mutex_);
    for (const auto& in : inputs_)
      if (in->ready && !in->done && in->sender == peer) {
        tid = in->tid.load();
        found = true;
      }
  }
  if (!found) {
    std::lock_guard<std::mutex> lk(outputs_mutex_);
    for (const auto& u : outputs_)
      if (!u->failed() && u->target() == peer) {
        tid = -1;
        found = true;
      }
  }
  if (!found) return false;
  add_sched(result, tid, tid > 0 ? static_cast<pid_t>(tid) : 0);
  Bottle& qos = result.addList();
  qos.addString("qos");
  Bottle& d = qos.addList();
  add_entry(d, "tos", Value::makeInt32(0));
  return true;
}

Bottle PortCore::propertyCommand(const Bottle& cmd) {
  const std::string action = cmd.get(1).asString().substr(0, 4);
  const std::string key = cmd.get(2).asString();
  Bottle result;
  if (action == "get") {
    if (key.empty()) {
      std::lock_guard<std::mutex> lk(properties_mutex_);
      for (const auto& [k, v] : properties_) add_entry(result, k, v);
      return result;
    }
    if (key[0] != '/') {
      std::lock_guard<std::mutex> lk(properties_mutex_);
      if (auto it = properties_.find(key); it != properties_.end()) result.add(it->second);
      return result;
    }
    if (key == name_) {
      addSelfDescription(result);
      return result;
    }
    if (!addConnectionDescription(result, key)) {
      result.addVocab32("fail");
      result.addString("cannot find any connection to/from " + key);
    }
    return result;
  }
  if (action == "set") {
    {
      std::lock_guard<std::mutex> lk(properties_mutex_);
      properties_[key] = cmd.get(3);
    }
    // Scheduling and type of service (process / sched / qos groups) are not changed by vtloc.
    const bool asks_scheduling = !cmd.findGroup("process").empty() ||
                                 !cmd.findGroup("sched").empty() || !cmd.findGroup("qos").empty();
    return ok_or_fail(!asks_scheduling);
  }
  result.addVocab32("fail");
  result.addString("property action not known");
  return result;
}

}  // namespace vtloc::ports
