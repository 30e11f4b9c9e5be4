#include "vtloc/ports/name_config.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vtloc/ports/bottle.h"

namespace vtloc::ports {
namespace fs = std::filesystem;

namespace {
std::string env(const char* name) {
  const char* v = std::getenv(name);
  return v ? std::string(v) : std::string();
}
}  // namespace

fs::path yarp_config_home() {
  if (std::string v = env("YARP_CONFIG_HOME"); !v.empty()) return v;
  if (std::string v = env("XDG_CONFIG_HOME"); !v.empty()) return fs::path(v) / "yarp";
  return fs::path(env("HOME")) / ".config" / "yarp";
}

std::string yarp_namespace() {
  if (std::string v = env("YARP_NAMESPACE"); !v.empty()) {
    try {
      Bottle b = Bottle::fromString(v);
      if (b.size() > 0) return b.get(0).isString() ? b.get(0).asString() : b.get(0).toString();
    } catch (const std::exception&) {
    }
  }
  std::ifstream in(yarp_config_home() / "yarp_namespace.conf");
  std::string word;
  if (in >> word) return word;
  return "/root";
}

std::string name_server_file_name(std::string_view ns) {
  if (ns == "/root") return "yarp.conf";
  std::string s;
  for (char c : ns) s.push_back(std::isalnum(static_cast<unsigned char>(c)) ? c : '_');
  return s + ".conf";
}

fs::path name_server_file() { return yarp_config_home() / name_server_file_name(yarp_namespace()); }

NameServerAddress parse_name_server_config(std::string_view text, const std::string& origin) {
  std::istringstream in{std::string(text)};
  std::string first;
  in >> first;
  NameServerAddress a;
  if (!first.empty() && first[0] == '[') {
    // INI form: [name] host H / port P.
    std::istringstream lines{std::string(text)};
    std::string line, group;
    while (std::getline(lines, line)) {
      std::istringstream ls(line);
      std::string key, value;
      ls >> key;
      if (key.empty()) continue;
      if (key[0] == '[') {
        group = key;
        continue;
      }
      ls >> value;
      if (group == "[name]" && key == "host") a.host = value;
      if (group == "[name]" && key == "port") a.port = std::atoi(value.c_str());
    }
  } else {
    std::string port_text;
    a.host = first;
    in >> port_text;
    std::string mode;
    if (in >> mode) a.mode = mode;
    char* end = nullptr;
    long p = std::strtol(port_text.c_str(), &end, 10);
    a.port = (end && *end == '\0') ? static_cast<int>(p) : 0;
  }
  if (a.host.empty() || a.port <= 0 || a.port > 65535)
    throw std::runtime_error(origin +
                             ": expected \"HOST PORT [MODE]\" (e.g. \"127.0.0.1 10000 yarp\")");
  return a;
}

std::optional<NameServerAddress> read_name_server_file(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_name_server_config(ss.str(), file.string());
}

NameServerAddress find_name_server() {
  fs::path f = name_server_file();
  auto a = read_name_server_file(f);
  if (!a)
    throw std::runtime_error("no name server configured: " + f.string() +
                             " does not exist (run vtloc-server --write, or set YARP_CONFIG_HOME)");
  return *a;
}

void write_name_server_file(const fs::path& file, const NameServerAddress& a) {
  if (file.has_parent_path()) fs::create_directories(file.parent_path());
  fs::path tmp = file;
  tmp += ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << a.host << ' ' << a.port << ' ' << a.mode << '\n';
  }
  fs::rename(tmp, file);  // readers never see a half-written file
}

bool is_valid_port_name(std::string_view name) {
  if (name.size() < 2 || name[0] != '/' || name.back() == '/') return false;
  for (char c : name)
    if (std::isspace(static_cast<unsigned char>(c)) || c == '\0') return false;
  return true;
}

}  // namespace vtloc::ports
