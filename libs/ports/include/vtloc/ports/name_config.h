#pragma once
// Finding the name server exactly as YARP clients do (protocol reference §1.1):
// $YARP_CONFIG_HOME (else $XDG_CONFIG_HOME/yarp, else ~/.config/yarp), the namespace from
// $YARP_NAMESPACE or yarp_namespace.conf (default /root), and the server file for it.
// There is deliberately no multicast fallback.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace vtloc::ports {

struct NameServerAddress {
  std::string host;
  int port = 0;
  std::string mode = "yarp";
};

std::filesystem::path yarp_config_home();
std::string yarp_namespace();
// "yarp.conf" for /root, else the namespace with non-alphanumerics as '_' plus ".conf".
std::string name_server_file_name(std::string_view ns);
std::filesystem::path
name_server_file();  // yarp_config_home() / name_server_file_name(yarp_namespace())

// Parses "HOST PORT [MODE]" or the INI form ([name] host/port); throws std::runtime_error
// naming the file when it is malformed. nullopt if the file does not exist.
std::optional<NameServerAddress> read_name_server_file(const std::filesystem::path& file);
NameServerAddress parse_name_server_config(std::string_view text, const std::string& origin);
// The address of the server, or std::runtime_error saying which file is missing.
NameServerAddress find_name_server();
// Writes the one-line form "HOST PORT yarp\n" (creating directories), as yarpserver --write.
void write_name_server_file(const std::filesystem::path& file, const NameServerAddress& a);

// Port-name rules of NetworkBase::is_valid_port_name: starts with '/', no trailing '/', no spaces.
bool is_valid_port_name(std::string_view name);

}  // namespace vtloc::ports
