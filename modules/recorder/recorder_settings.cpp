#include "recorder_settings.h"

#include <sstream>
#include <stdexcept>

#include "vtloc/ports/output_path.h"
#include "vtloc/ports/settings_reader.h"

namespace vtloc::recorder {

const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> k = {
      "name",           "output_dir",        "session",           "overwrite",   "autostart",
      "ports",          "point_cloud_ports", "image_ports",       "depth_ports", "stamp",
      "connect_period", "flush_period",      "max_message_bytes", "max_queue_mb"};
  return k;
}

void check_session_name(const std::string& session) {
  if (session.empty() || session == "." || session == "..")
    throw std::invalid_argument("must be a folder name (not empty, \".\" or \"..\")");
  for (char c : session) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-';
    if (!ok)
      throw std::invalid_argument(
          "may hold only letters, digits, '.', '_' and '-' (one folder "
          "inside output_dir)");
  }
}

std::vector<std::string> port_list(const ports::ResourceFinder& rf, const std::string& key) {
  std::vector<std::string> out;
  const ports::SettingsReader reader(rf);
  if (!rf.check(key)) return out;
  const ports::Bottle group = rf.findGroup(key).tail();
  auto add_words = [&](const std::string& text) {
    std::istringstream in(text);
    for (std::string w; in >> w;) {
      if (w.front() != '/') reader.fail(key, "\"" + w + "\" is not a port name (starts with '/')");
      out.push_back(w);
    }
  };
  for (const ports::Value& v : group.items()) {
    if (v.isList()) {
      for (const ports::Value& inner : v.asList()->items()) add_words(inner.asString());
    } else if (v.isString()) {
      add_words(v.asString());
    } else {
      reader.fail(key, "must list port names");
    }
  }
  return out;
}

RecorderSettings read_settings(const ports::ResourceFinder& rf) {
  rf.validateKeys(top_level_keys());
  RecorderSettings s;
  const ports::SettingsReader top(rf);
  s.name = top.port_prefix("name", s.name);
  s.output_dir = ports::read_output_dir(top, "output_dir");
  s.session = rf.getString("session", s.session);
  try {
    check_session_name(s.session);
  } catch (const std::invalid_argument& e) {
    top.fail("session", e.what());
  }
  s.overwrite = rf.getBool("overwrite", s.overwrite);
  s.autostart = rf.getBool("autostart", s.autostart);
  for (const std::string& p : port_list(rf, "ports")) s.ports.push_back({p, PayloadKind::bottle});
  for (const std::string& p : port_list(rf, "point_cloud_ports"))
    s.ports.push_back({p, PayloadKind::point_cloud});
  for (const std::string& p : port_list(rf, "image_ports"))
    s.ports.push_back({p, PayloadKind::image});
  for (const std::string& p : port_list(rf, "depth_ports"))
    s.ports.push_back({p, PayloadKind::depth});
  for (std::size_t i = 0; i < s.ports.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (s.ports[i].port == s.ports[j].port)
        top.fail(s.ports[i].kind == PayloadKind::bottle
                     ? "ports"
                     : payload_kind_name(s.ports[i].kind) + "_ports",
                 s.ports[i].port + " is listed twice");
  const std::string stamp = top.choice("stamp", "auto", {"auto", "rx", "tx", "tx+rx"});
  s.stamps.rx_time = stamp == "rx" || stamp == "tx+rx";
  s.stamps.tx_time = stamp == "tx" || stamp == "tx+rx";
  s.connect_period = top.in_range("connect_period", s.connect_period, 0.05, 60.0);
  s.flush_period = top.in_range("flush_period", s.flush_period, 0.01, 60.0);
  s.max_message_bytes = static_cast<std::size_t>(top.integer(
      "max_message_bytes", static_cast<std::int64_t>(s.max_message_bytes), 64, 1ll << 31));
  s.max_queue_mb = static_cast<std::size_t>(
      top.integer("max_queue_mb", static_cast<std::int64_t>(s.max_queue_mb), 1, 1 << 20));
  return s;
}

}  // namespace vtloc::recorder
