#pragma once
// Everything vtloc-player reads from its ResourceFinder (vtloc-player.ini, or the defaults
// below), validated once; errors name the file, line and key.
#include <filesystem>
#include <string>
#include <vector>

#include "vtloc/ports/resource_finder.h"

namespace vtloc::player {

struct PlayerSettings {
  std::string name = "vtloc-player";  // port prefix of the RPC port: /<name>/rpc
  std::filesystem::path dir;          // required: the folder holding the dataset folders
  std::string prefix;                 // "" or "/P": datasets replay on P + the recorded port
  double speed = 1.0;                 // the recording's seconds per second
  bool loop = false;
  bool autoplay = false;  // play at launch (else: rpc play, once the readers are connected)
  bool strict = true;     // each write waits for the previous one on the port (nothing dropped)
};

PlayerSettings read_settings(const ports::ResourceFinder& rf);
const std::vector<std::string>& top_level_keys();

}  // namespace vtloc::player
