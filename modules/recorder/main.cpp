// vtloc-recorder: records ports into folders in YARP's dataset format (yarpdatadumper's), one
// folder per port with info.log and data.log. See recorder_module.h for the ports and
// conf/vtloc-recorder.ini for every setting.
#include <vector>

#include "recorder_module.h"
#include "repeated_option.h"

namespace {

constexpr const char* kHelp =
    R"(vtloc-recorder: records ports in YARP's dataset format (as yarpdatadumper does).

usage: vtloc-recorder [--from vtloc-recorder.ini] [--ports "/a /b"] [--ports /c ...] [--key value]

Configuration (ResourceFinder): --from FILE (default vtloc-recorder.ini, found in conf/); any
key can be overridden on the command line. Unknown keys are errors.
  name NAME              port prefix (default vtloc-recorder)
  output_dir DIR         every file goes inside DIR (created; default: the working directory)
  session NAME           the session folder output_dir/NAME (default session; NAME_00001, ...
                         when it exists, as the dumper numbers its folders)
  overwrite BOOL         reuse output_dir/NAME (default false)
  ports LIST             ports recorded as Bottles (repeat --ports or give "/a /b")
  point_cloud_ports LIST ports sending yarp::sig::PointCloud<DataXYZ>, recorded as Bottles of
                         (x y z) points
  image_ports LIST       ports sending images: each a .ppm (colour) or .pgm (grey) file and a
                         line "00000012.ppm [rgb]", as yarpdatadumper --type image
  depth_ports LIST       ports sending float depth images: .float files, as --type depth
  autostart BOOL         record at launch when ports are given (default true)
  stamp auto|rx|tx|tx+rx the time stamps of each line, as the dumper's flags: auto (none: the
                         sender's time when an envelope came, else the receiver's), rx
                         (--rxTime), tx (--txTime), tx+rx (both)
  connect_period S       s between connection checks and retries (default 1)
  flush_period S         s between flushes of data.log (default 1)
  max_message_bytes N, max_queue_mb MB   input and write-queue bounds

Files: output_dir/SESSION/<port folder>/{info.log,data.log}, the port folder named after the
source as the dumper names it (/sim/cloud:o -> sim/cloud_o). YARP's yarpdataplayer and
vtloc-player replay them.

Ports (prefix /<name>):
  <source>:i   one input per recorded source (e.g. /vtloc-recorder/sim/cloud:o:i), connected
               from the source through the name server (again whenever the connection is lost)
  rpc          help, add PORT [bottle|point_cloud|image|depth], remove PORT, start [SESSION], stop, status,
               quit

Needs a running name server (vtloc-server). Stops on quit, SIGINT or SIGTERM, writing what it
received.
)";

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args = vtloc::recorder::merge_repeated_option(
      std::vector<std::string>(argv + 1, argv + argc), "ports");
  std::vector<const char*> merged{argv[0]};
  for (const std::string& a : args) merged.push_back(a.c_str());
  vtloc::ports::ResourceFinder rf;
  rf.setDefaultConfigFile("vtloc-recorder.ini");
  vtloc::recorder::RecorderModule module;
  return vtloc::ports::run_module_main(module, rf, static_cast<int>(merged.size()), merged.data(),
                                       kHelp);
}
