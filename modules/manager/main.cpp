// vtloc-manager: runs a yarpmanager application file on this machine (see app_runner.h).
#include <signal.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app_runner.h"
#include "vtloc/ports/application.h"
#include "vtloc/ports/ini_error.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-manager: run a yarpmanager application (here and on yarprun nodes).

usage: vtloc-manager --application FILE.xml [--run] [--connect] [--stop-after S] [options]

  --application FILE  the application XML (yarpmanager format; nested applications are looked
                      up by <name> among the .xml files of the same directory)
  --run               start every module: wait for its <dependencies> ports (with their
                      timeouts), then start it with its parameters, environment, <prefix>
                      (YARP_PORT_PREFIX) and workdir. Node localhost (or 127.0.0.1): here,
                      the executable looked up next to vtloc-manager, then in $PATH. Any other
                      node: by the node server /NODE (vtloc-run --server /NODE, or YARP's
                      yarprun), which must be registered before anything starts. Then supervise until SIGINT/SIGTERM, --stop-after, or every module
                      has ended, and stop the modules: SIGTERM, then SIGKILL after --grace.
                      A module whose <ensure><restart>on-failure</restart></ensure> (or always;
                      attribute max, default 5) asks for it is started again 1 s after it ends.
  --connect           make the <connection>s with their protocol (after --run's start),
                      retrying until both ports exist or --connect-timeout passes; with --run,
                      the connections are kept up: checked every second, and one that is
                      missing (cut, or lost with a module that died or restarted) is made again
                      as soon as both ends exist
  --stop-after S      stop the application S seconds after it started
  --grace S           seconds between SIGTERM and SIGKILL (default 10)
  --connect-timeout S seconds for all connections (default 20)
  --json              print the final state (modules, connections) as JSON on stdout
  --help              this text

Without --run and --connect the file is loaded and checked, and its content printed.
Needs a running name server (vtloc-server, or yarpserver) for --run and --connect; talks only
to it and to the ports and node servers it names. Progress lines go to stderr. Exit status: 0 when everything started and stopped cleanly
(with --connect alone: every connection made), 1 otherwise, 2 on bad usage.
)";

volatile std::sig_atomic_t g_stop = 0;

void on_signal(int) { g_stop = g_stop + 1; }

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr, "vtloc-manager: %s (see --help)\n", why.c_str());
  std::exit(2);
}

double seconds_arg(const std::string& flag, const std::string& v) {
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (v.empty() || *end != '\0' || !std::isfinite(d) || d < 0)
    usage(flag + " expects a number of seconds >= 0, got '" + v + "'");
  return d;
}

// Nested <application name="X"> includes: the .xml file of the same directory named X.
vtloc::ports::Application resolve_nested(const std::filesystem::path& dir,
                                         const std::string& name) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() != ".xml") continue;
    try {
      auto app = vtloc::ports::load_application(entry.path());
      if (app.name == name) return app;
    } catch (const std::exception&) {
      // not an application file, or a broken one: not the one we look for
    }
  }
  throw std::runtime_error("nested application '" + name + "' not found in " + dir.string());
}

}  // namespace

int main(int argc, char** argv) {
  namespace vm = vtloc::manager;
  std::string file;
  vm::RunOptions options;
  bool json = false;
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) usage(a + " needs a value");
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kHelp, stdout);
      return 0;
    } else if (a == "--application" || a == "--from") {
      file = value();
    } else if (a == "--run") {
      options.run = true;
    } else if (a == "--connect") {
      options.connect = true;
    } else if (a == "--stop-after") {
      options.stop_after = seconds_arg(a, value());
    } else if (a == "--grace") {
      options.grace = seconds_arg(a, value());
    } else if (a == "--connect-timeout") {
      options.connect_timeout = seconds_arg(a, value());
    } else if (a == "--json") {
      json = true;
    } else {
      usage("unknown option '" + a + "'");
    }
  }
  if (file.empty()) usage("--application FILE is required");

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::signal(SIGPIPE, SIG_IGN);

  try {
    vtloc::ports::Application app = vtloc::ports::load_application(file);
    if (!app.applications.empty()) {
      const auto dir = std::filesystem::path(file).parent_path();
      app = vtloc::ports::flatten_application(app, [&](const std::string& name) {
        return resolve_nested(dir.empty() ? "." : dir, name);
      });
    }
    vm::AppRunner runner(app, options, g_stop);
    int rc = 0;
    if (!options.run && !options.connect) {
      runner.check();
      if (!json) {
        std::printf("application %s (%s): %zu modules, %zu connections\n", app.name.c_str(),
                    app.file.c_str(), app.modules.size(), app.connections.size());
        for (const auto& m : app.modules)
          std::printf("  module %s on %s: %s\n", m.name.c_str(), m.node.c_str(),
                      m.parameters.c_str());
        for (const auto& c : app.connections)
          std::printf("  connection %s -> %s %s\n", c.from.c_str(), c.to.c_str(),
                      c.protocol.c_str());
      }
    } else {
      rc = runner.execute();
    }
    if (json) std::cout << runner.report().dump() << "\n";
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vtloc-manager: %s\n", e.what());
    return 1;
  }
}
