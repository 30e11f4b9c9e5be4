#pragma once
// yarpmanager application files (reference §7, mgr/xmlapploader.cpp) loaded into plain structs.
// A manager launches `modules` (fork/exec or through a yarprun node) and then makes
// `connections`; this header only describes the file, it starts nothing.
//
// Text of every field is expanded: `$ENV{X}` from the environment and `${x}` from the
// application's `<var name="x">` elements. An unset variable, an unknown element, a missing
// required element (<name> of the application, of a module, <from>/<to> of a connection) or
// malformed XML throws ConfigError naming the file, line and element.

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vtloc::ports {

struct AppAuthor {
  std::string name;
  std::string email;
};

// `<port timeout="s" request="..." reply="...">/name</port>`: wait until the port exists (and,
// when request is set, until it answers `reply`). timeout 0 means no limit.
struct AppPortDependency {
  std::string port;
  double timeout = 0.0;
  std::string request;
  std::string reply;
};

struct AppModule {
  std::string name;  // the executable
  std::string parameters;
  std::string node = "localhost";  // localhost = launch locally, else a yarprun server port
  std::string prefix;              // exported as YARP_PORT_PREFIX
  std::vector<std::pair<std::string, std::string>> environment;  // from "A=1;B=2", in order
  std::string workdir;
  std::string stdio;
  std::string display;
  std::string deployer;
  std::vector<AppPortDependency> dependencies;
  double wait_start = 0.0;  // <ensure><wait when="start">s</wait>
  double wait_stop = 0.0;   // <ensure><wait when="stop">s</wait>
  // vtloc's <ensure><restart max="N">never|on-failure|always</restart> (yarpmanager ignores
  // it with an "Unrecognized tag" warning): what vtloc-manager does when the module ends while
  // the application runs.
  enum class Restart { never, on_failure, always };
  Restart restart = Restart::never;
  int max_restarts = 5;  // then the module stays ended (a crash loop is not hidden)
  int line = 0;          // where the <module> element starts
};

struct AppConnection {
  std::string from;
  std::string to;
  std::string protocol;  // carrier; empty = the destination's registered type
  bool from_external = false;
  bool to_external = false;
  bool persist = false;
  std::string qos;
  std::string id;
  int line = 0;
};

// A nested `<application>`: another application (found by name) started with a prefix.
struct AppInclude {
  std::string name;
  std::string prefix;
  int line = 0;
};

struct Application {
  std::string name;  // spaces replaced by '_' as yarpmanager does
  std::string description;
  std::string version;
  std::vector<AppAuthor> authors;
  std::map<std::string, std::string> vars;
  std::vector<AppPortDependency> dependencies;  // external ports the whole application needs
  std::vector<AppModule> modules;
  std::vector<AppConnection> connections;
  std::vector<AppInclude> applications;
  std::string file;  // the file it was loaded from (or the label given to parse_application)
};

// Hard limit on the size of an application file.
inline constexpr std::size_t kMaxApplicationFileBytes = 4u << 20;

Application load_application(const std::filesystem::path& file);
Application parse_application(std::string_view xml, const std::string& file_label);

// Bounds of flatten_application: nesting depth, and modules (or connections) after expansion.
inline constexpr std::size_t kMaxApplicationNesting = 8;
inline constexpr std::size_t kMaxFlattenedEntries = 10000;

// Replaces every nested application by its modules and connections: the include's prefix is
// prepended to each module prefix and to every non-external connection endpoint (mgr/kbase.cpp).
// `resolve` maps an application name to the loaded application; it is called once per name.
// Throws ConfigError if an application includes itself (directly or through others), if the
// nesting is deeper than kMaxApplicationNesting, or if the expansion exceeds
// kMaxFlattenedEntries modules or connections.
Application flatten_application(const Application& app,
                                const std::function<Application(const std::string&)>& resolve);

}  // namespace vtloc::ports
