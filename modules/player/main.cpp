// vtloc-player: replays dataset folders (vtloc-recorder's or yarpdatadumper's) with their
// recorded timing, each on its recorded port. See player_module.h for the ports and
// conf/vtloc-player.ini for every setting.
#include "player_module.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-player: replays YARP datasets (vtloc-recorder's or yarpdatadumper's folders).

usage: vtloc-player --dir FOLDER [--prefix P] [--speed F] [--loop true] [--autoplay true]

Configuration (ResourceFinder): --from FILE (default vtloc-player.ini, found in conf/); any key
can be overridden on the command line. Unknown keys are errors.
  dir FOLDER       every folder under FOLDER (at any depth) holding info.log and data.log is a
                   dataset; each replays on the port its info.log names (required)
  prefix P         replay on P<port> instead (e.g. /replay: beside the live source)
  name NAME        the RPC port's prefix (default vtloc-player: /vtloc-player/rpc)
  speed F          recorded seconds per second (default 1)
  loop BOOL        start again after the last message (default false)
  autoplay BOOL    play at launch (default false: connect the readers, then rpc play)
  strict BOOL      each write waits for the previous one on its port, so that nothing is
                   dropped (default true; yarpdataplayer's default is false)

Each message goes out at its recorded time (the first stamp of its line) relative to the first
message of all datasets, with the envelope Stamp(recorded seq, recorded time) when it was
recorded with one. A line of data.log that does not parse, and a last line cut short, is skipped
and logged; a folder that cannot be read stops the start with its file and line.

RPC (/<name>/rpc): help, play, pause, stop, seek T, speed F, loop on|off, status, quit.
Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM.
)";

}  // namespace

int main(int argc, char** argv) {
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultConfigFile("vtloc-player.ini");
  vtloc::player::PlayerModule module;
  return vtloc::ports::run_module_main(module, rf, argc, argv, kHelp);
}
