#include "player_settings.h"

#include "vtloc/ports/settings_reader.h"

namespace vtloc::player {

const std::vector<std::string>& top_level_keys() {
  static const std::vector<std::string> k = {"name", "dir",      "prefix", "speed",
                                             "loop", "autoplay", "strict"};
  return k;
}

PlayerSettings read_settings(const ports::ResourceFinder& rf) {
  rf.validateKeys(top_level_keys());
  PlayerSettings s;
  const ports::SettingsReader top(rf);
  s.name = top.port_prefix("name", s.name);
  const std::string dir = rf.getString("dir", "");
  if (dir.empty()) top.fail("dir", "is required: the folder of the recording (--dir FOLDER)");
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) top.fail("dir", "\"" + dir + "\" is not a folder");
  s.dir = std::filesystem::canonical(dir, ec);
  s.prefix = rf.getString("prefix", s.prefix);
  while (!s.prefix.empty() && s.prefix.back() == '/') s.prefix.pop_back();
  if (!s.prefix.empty() && s.prefix.front() != '/') s.prefix.insert(s.prefix.begin(), '/');
  if (s.prefix.find_first_of(" \t\n") != std::string::npos)
    top.fail("prefix", "must be a port name prefix without spaces");
  s.speed = top.in_range("speed", s.speed, 0.01, 100.0);
  s.loop = rf.getBool("loop", s.loop);
  s.autoplay = rf.getBool("autoplay", s.autoplay);
  s.strict = rf.getBool("strict", s.strict);
  return s;
}

}  // namespace vtloc::player
