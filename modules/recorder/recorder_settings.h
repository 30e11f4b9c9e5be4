#pragma once
// Everything vtloc-recorder reads from its ResourceFinder (recorder.ini in context vtloc, or the
// defaults below), validated once. Unknown keys, wrong types and out-of-range values throw
// ports::ConfigError naming the file, line and key.
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "recorded_port.h"
#include "vtloc/dataset/stamp_policy.h"
#include "vtloc/ports/resource_finder.h"

namespace vtloc::recorder {

struct SourceSpec {
  std::string port;  // the source, e.g. /vtloc-simulator/contacts:o
  PayloadKind kind = PayloadKind::bottle;
};

struct RecorderSettings {
  std::string name = "vtloc-recorder";  // port prefix: /<name>/rpc, /<name><source>:i
  std::filesystem::path output_dir;     // absolute, canonical, created at start (key: ".")
  std::string session = "session";      // output_dir/<session>[_NNNNN]/<port folders>
  bool overwrite = false;               // reuse output_dir/<session> instead of a new suffix
  bool autostart = true;                // start recording at launch when ports are given
  std::vector<SourceSpec> ports;        // ports + point_cloud_ports
  dataset::StampFlags stamps;           // the dumper's --rxTime / --txTime
  double connect_period = 1.0;          // s between connection checks (and retries)
  double flush_period = 1.0;            // s between flushes of data.log
  std::size_t max_message_bytes = 64u << 20;
  std::size_t max_queue_mb = 256;  // messages waiting to be written; beyond: dropped, counted
};

RecorderSettings read_settings(const ports::ResourceFinder& rf);
const std::vector<std::string>& top_level_keys();

/// A session name: one folder name of letters, digits, '.', '_', '-' (not "." or ".."); throws
/// std::invalid_argument saying why not.
void check_session_name(const std::string& session);

/// The words of a port list value (`/a /b`, `(/a /b)` or "/a /b"); each must start with '/'.
std::vector<std::string> port_list(const ports::ResourceFinder& rf, const std::string& key);

}  // namespace vtloc::recorder
