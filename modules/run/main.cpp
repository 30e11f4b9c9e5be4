// vtloc-run: a yarprun-compatible node server, so that a machine without YARP can host modules
// that `yarp run --on /NODE`, yarpmanager or vtloc-manager (<node>/NODE</node>) start there.
#include "run_server_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-run: a node server speaking yarprun's protocol (yarprun --server /NODE).

usage: vtloc-run --server /NODE [--max_processes N] [--stop_grace S]

  server /NODE       the node's port name (required); registered with `yarprun true`
  max_processes N    processes running at once (default 64; 1..4096)
  stop_grace S       s between SIGTERM and SIGKILL to the processes when vtloc-run ends (5)

Requests (Bottles of groups, as `yarp run --on /NODE ...` and yarpmanager send them):
  (cmd "PROGRAM ARGS") (as TAG) [(workdir DIR)] [(env "K=V;K2=V2")]   start TAG
  (sigterm TAG)  (kill TAG SIGNUM)  (sigtermall)  (isrunning TAG)  (ps)  (which FILE)  (exit)
PROGRAM is looked up in the working directory, next to vtloc-run, then in $PATH. The processes
inherit vtloc-run's stdout and stderr. Needs a running name server. Stops on (exit), SIGINT or
SIGTERM, and then stops every process it started.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultConfigFile("vtloc-run.ini");
  vtloc::run_server::RunServerModule module;
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp);
}
