#pragma once
// ResourceFinder: a module's configuration from its command line and .ini files, as YARP's
// (reference §6, os/ResourceFinder.cpp).
//
// configure(argc, argv):
//   1. the command line is parsed (ini_command_line.h); `--context X` replaces the default
//      context; `--policy` is accepted and ignored (YARP 2 policies no longer exist);
//   2. if `--from FILE` (or setDefaultConfigFile) names a file, findFile locates it and it is
//      parsed (ini_parser.h); [include]s are looked up next to it, then with findFile;
//      [import CONTEXT FILE] with a fresh finder in CONTEXT (YARP builds a new one);
//   3. the command line is applied again on top, so `--key v` and `--GROUP::key v` win over the
//      file. Keys set by setDefault() are used only when neither defines the key.
//   Every configuration error throws ConfigError (ports' error style, errors.h): a user-given
//   --from that cannot be found ("<command line>: cannot find config file ..."), a malformed
//   file or command line (naming file and line). configure returns true (YARP's signature).
//
// findFile(name) search order, as YARP 3.12.3's findFileBaseInner; the first existing regular
// file wins (findPath: the first directory):
//   0. `name` itself if absolute;
//   1. the current directory;
//   2. the directory of the main config file, only if that file was found in the current
//      directory (or given as an absolute path): "near main";
//   3. <root>/robots/$YARP_ROBOT_NAME/ for each root; robots/default/ when YARP_ROBOT_NAME is
//      unset (set but empty: robots/ itself);
//   4. if a context is set and the main config file was NOT found near main (step 2 unused):
//      <root>/contexts/<context>/ for each root. So `--from x.ini` found in the working
//      directory makes the module ignore its context, as in YARP;
//   5. each root itself.
//   The roots, in order:
//        $YARP_CONFIG_HOME  (default $XDG_CONFIG_HOME/yarp, else ~/.config/yarp)   user config
//        $YARP_DATA_HOME    (default $XDG_DATA_HOME/yarp, else ~/.local/share/yarp)   user data
//        $YARP_CONFIG_DIRS  (':'-separated; default each $XDG_CONFIG_DIRS entry + /yarp,
//                            else /etc/xdg/yarp)                                        sysadmin
//        $YARP_DATA_DIRS    (':'-separated; default each $XDG_DATA_DIRS entry + /yarp,
//                            else /usr/local/share/yarp:/usr/share/yarp)                installed
//        path.d roots:      the first $YARP_DATA_DIRS entry having config/path.d; its *.ini
//                            files, in name order, read as one text, list bundles
//                            `[search NAME]` with `path DIR1 DIR2 ...` (as YARP's path.d)
//        the project's conf/: $VTLOC_CONF_DIR if set (set it empty to disable), else the
//                            source tree's conf/ (the checkout this library was built from);
//                            vtloc's own addition, always last.
//   searchPath() lists these directories in order, existing or not. getHomeContextPath() is the
//   main config file's directory when near main (YARP's rule), else
//   $YARP_DATA_HOME/contexts/<context>.
//   Unlike YARP (which takes anything that exists), findFile accepts only regular files and
//   findPath only directories; findFile(key) does not first look `key` up in the
//   configuration.
//
// Lookups follow YARP: find(k) is the first value, findGroup(g) the whole `g (k v) ...` list.
// The typed getters throw ConfigError naming the file, line, group and key on a wrong type;
// validateKeys/validateGroup reject unknown keys with a "did you mean" suggestion.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vtloc/ports/bottle.h"
#include "vtloc/ports/ini_parser.h"
#include "vtloc/ports/ini_property.h"

namespace vtloc::ports {

/// A file as YARP's ResourceFinder singleton finds one outside any context (auth.conf): in the
/// search roots above, in order (not the working directory); "" if none.
std::string find_yarp_file(std::string_view name);

class ResourceFinder {
 public:
  ResourceFinder() = default;

  void setDefaultContext(std::string context) { context_ = std::move(context); }
  void setDefaultConfigFile(std::string file) { default_config_ = std::move(file); }
  // Used when neither the file nor the command line defines `key`.
  void setDefault(const std::string& key, const Value& value);
  void setLimits(const IniLimits& limits) { limits_ = limits; }

  bool configure(int argc, const char* const argv[], bool skip_first = true);
  bool configure(const std::vector<std::string>& args);  // args exclude the program name

  // ---- YARP lookups
  bool check(std::string_view key) const;
  Value check(std::string_view key, const Value& fallback) const;
  Value find(std::string_view key) const;         // null when missing
  Bottle findGroup(std::string_view name) const;  // empty when missing
  // The group as a ResourceFinder of its own (same context and search path), for typed
  // lookups and validation inside it. Empty when the group is missing.
  ResourceFinder findNestedResourceFinder(std::string_view group) const;
  bool isNull() const { return config_.empty() && defaults_.empty(); }

  // ---- typed getters: the default when `key` is missing, ConfigError when it has the wrong
  // type or more than one value.
  std::string getString(std::string_view key, const std::string& fallback) const;
  double getDouble(std::string_view key, double fallback) const;
  std::int64_t getInt(std::string_view key, std::int64_t fallback) const;
  bool getBool(std::string_view key, bool fallback) const;  // true/false, or 0/1
  // `key 1 2 3` or `key (1 2 3)`; `size` >= 0 requires exactly that many numbers.
  std::vector<double> getDoubles(std::string_view key, std::vector<double> fallback,
                                 int size = -1) const;
  // The same getters for keys that must be present.
  std::string requireString(std::string_view key) const;
  double requireDouble(std::string_view key) const;
  std::int64_t requireInt(std::string_view key) const;
  std::vector<double> requireDoubles(std::string_view key, int size = -1) const;

  // ConfigError for the first key of this level (or of `group`) that is not in `known`,
  // naming its file, line and group, with a "did you mean". from/context/policy are allowed
  // at the top level. Groups are keys too: list the group names you accept.
  void validateKeys(const std::vector<std::string>& known) const;
  void validateGroup(std::string_view group, const std::vector<std::string>& known) const;

  // ---- files
  std::string findFile(std::string_view name) const;  // "" when not found
  std::string findPath(std::string_view name) const;  // the same for a directory
  std::vector<std::filesystem::path> searchPath() const;
  const std::string& getContext() const { return context_; }
  // Where this context's user files go: near main, the main config file's directory; else
  // <$YARP_DATA_HOME>/contexts/<context> (not created; "" without a context or a user data
  // directory).
  std::string getHomeContextPath() const;
  const std::string& configFile() const { return config_file_; }  // "" when none was loaded

  const IniProperty& property() const { return config_; }
  std::string toString() const { return config_.to_bottle().toString(); }

 private:
  const IniEntry* entry(std::string_view key) const;
  const Value& single(const IniEntry& e) const;
  [[noreturn]] void typeError(const IniEntry& e, const std::string& expected) const;
  [[noreturn]] void missing(std::string_view key) const;
  std::string where() const;  // " in group [a/b]" or ""
  // findFile for the main config file; notes whether it was found in the working directory.
  std::string find_main_file(const std::string& name);

  IniProperty config_;
  IniProperty defaults_;
  IniLimits limits_;
  std::string context_;
  std::string default_config_;
  std::string config_file_;
  std::string config_dir_;
  std::string group_path_;      // for nested finders
  bool use_near_main_ = false;  // the main config file was found in the working directory
};

}  // namespace vtloc::ports
