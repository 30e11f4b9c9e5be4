// libFuzzer target: the yarpmanager application reader (ports::parse_application) and the
// flattening of nested applications must either succeed or throw ConfigError on any input; any
// other exception, crash, leak or UB is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "vtloc/ports/application.h"
#include "vtloc/ports/ini_error.h"

namespace vp = vtloc::ports;

// The committed application files use $ENV{VTLOC_CONF_DIR}: set it so that the seeds parse
// through to the end instead of stopping at the unset variable.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  setenv("VTLOC_CONF_DIR", "/fuzz/conf", 1);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  try {
    const vp::Application app = vp::parse_application(xml, "fuzz.xml");
    // One nested application: it resolves to this one again, a cycle that must end at the depth
    // bound with a ConfigError. Several: each resolves to a small leaf (resolving them all to
    // this one would grow as n^8 by construction, which says nothing about the reader).
    vp::Application leaf;
    leaf.name = "leaf";
    leaf.modules.push_back({});
    leaf.modules.back().name = "leaf-module";
    leaf.connections.push_back({});
    leaf.connections.back().from = "/leaf/out";
    leaf.connections.back().to = "/leaf/in";
    const bool cycle = app.applications.size() == 1;
    const vp::Application flat =
        vp::flatten_application(app, [&](const std::string&) { return cycle ? app : leaf; });
    if (cycle) std::abort();  // the cycle was not refused
    if (flat.modules.size() != app.modules.size() + app.applications.size()) std::abort();
  } catch (const vp::ConfigError&) {
  }
  return 0;
}
