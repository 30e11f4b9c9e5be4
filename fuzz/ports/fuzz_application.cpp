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
    // Every nested application resolves to this one again: a cycle that must be refused.
    if (!app.applications.empty()) {
      bool refused = false;
      try {
        vp::flatten_application(app, [&](const std::string&) { return app; });
      } catch (const vp::ConfigError&) {
        refused = true;
      }
      if (!refused) std::abort();
    }
    // Each resolves to a small leaf instead: one module more per include.
    vp::Application leaf;
    leaf.name = "leaf";
    leaf.modules.push_back({});
    leaf.modules.back().name = "leaf-module";
    leaf.connections.push_back({});
    leaf.connections.back().from = "/leaf/out";
    leaf.connections.back().to = "/leaf/in";
    const vp::Application flat =
        vp::flatten_application(app, [&](const std::string&) { return leaf; });
    if (flat.modules.size() != app.modules.size() + app.applications.size()) std::abort();
  } catch (const vp::ConfigError&) {
  }
  return 0;
}
