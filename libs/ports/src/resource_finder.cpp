#include "vtloc/ports/resource_finder.h"

#include <algorithm>

#include "vtloc/ports/ini_command_line.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/ini_suggest.h"

namespace vtloc::ports {
namespace {

bool is_reserved_top_key(const std::string& key) {
  return key == "from" || key == "context" || key == "policy";
}

std::string option_text(const IniEntry& e) {
  if (e.group) return "a group";
  if (e.values.empty()) return "no value";
  return "'" + e.values.toString() + "'";
}

}  // namespace

void ResourceFinder::setDefault(const std::string& key, const Value& value) {
  Bottle b;
  b.add(value);
  defaults_.put(key, std::move(b), {"<default>", 0});
}

bool ResourceFinder::configure(int argc, const char* const argv[], bool skip_first) {
  std::vector<std::string> args;
  for (int i = skip_first ? 1 : 0; i < argc; ++i) args.emplace_back(argv[i]);
  return configure(args);
}

bool ResourceFinder::configure(const std::vector<std::string>& args) {
  const IniProperty cmd = parse_command_line(args);
  if (const IniEntry* e = cmd.lookup("context")) {
    if (e->group || e->values.size() != 1 || e->values.get(0).asString().empty()) {
      throw ConfigError(kCommandLineOrigin, 0, "--context needs one name");
    }
    context_ = e->values.get(0).asString();
  }
  std::string from = default_config_;
  bool user_given = false;
  if (const IniEntry* e = cmd.lookup("from")) {
    if (e->group || e->values.size() != 1 || e->values.get(0).asString().empty()) {
      throw ConfigError(kCommandLineOrigin, 0, "--from needs one file name");
    }
    from = e->values.get(0).asString();
    user_given = true;
  }
  const std::string path = find_main_file(from);
  if (path.empty()) {
    config_.merge(cmd);
    if (!user_given) return true;  // no or a missing default config file is not an error
    std::string why = "cannot find config file '" + from + "'" +
                      (context_.empty() ? std::string() : " (context '" + context_ + "')") +
                      "; searched:";
    for (const auto& dir : searchPath()) {
      why += ' ';  // not `" " + string`: GCC 12 -O3 reports a false -Wrestrict on it
      why += dir.string();
    }
    throw ConfigError(kCommandLineOrigin, 0, why);
  }
  IniParseOptions options;
  options.limits = limits_;
  options.resolve = [this](const std::string& context, const std::string& name) {
    if (context.empty()) return findFile(name);
    // YARP's [import] asks a fresh ResourceFinder: this one's near-main state does not apply.
    ResourceFinder other;
    other.context_ = context;
    return other.findFile(name);
  };
  const IniProperty file = parse_ini_file(path, options);
  config_file_ = path;
  config_dir_ = std::filesystem::path(path).parent_path().string();
  config_.merge(file);
  config_.merge(cmd);  // the command line wins over the file
  return true;
}

const IniEntry* ResourceFinder::entry(std::string_view key) const {
  if (const IniEntry* e = config_.lookup(key)) return e;
  return defaults_.lookup(key);
}

bool ResourceFinder::check(std::string_view key) const { return entry(key) != nullptr; }

Value ResourceFinder::check(std::string_view key, const Value& fallback) const {
  return check(key) ? find(key) : fallback;
}

Value ResourceFinder::find(std::string_view key) const {
  const IniEntry* e = entry(key);
  if (e == nullptr) return Value();
  return e->group ? IniProperty::entry_bottle(*e).get(1) : e->values.get(0);
}

Bottle ResourceFinder::findGroup(std::string_view name) const {
  const IniEntry* e = entry(name);
  return e ? IniProperty::entry_bottle(*e) : Bottle();
}

ResourceFinder ResourceFinder::findNestedResourceFinder(std::string_view group) const {
  ResourceFinder nested = *this;
  nested.config_ = IniProperty();
  nested.defaults_ = IniProperty();
  nested.group_path_ =
      group_path_.empty() ? std::string(group) : group_path_ + "/" + std::string(group);
  if (const IniEntry* e = entry(group)) {
    if (!e->group) {
      throw ConfigError(e->origin.file, e->origin.line,
                        "'" + std::string(group) + "'" + where() + " is a key, but a group [" +
                            std::string(group) + "] is expected");
    }
    nested.config_ = *e->group;
  }
  return nested;
}

std::string ResourceFinder::where() const {
  return group_path_.empty() ? std::string() : " in group [" + group_path_ + "]";
}

void ResourceFinder::typeError(const IniEntry& e, const std::string& expected) const {
  throw ConfigError(
      e.origin.file, e.origin.line,
      "key '" + e.key + "'" + where() + ": expected " + expected + ", got " + option_text(e));
}

void ResourceFinder::missing(std::string_view key) const {
  std::string option = group_path_;
  for (std::size_t p = option.find('/'); p != std::string::npos; p = option.find('/')) {
    option.replace(p, 1, "::");
  }
  option = "--" + (option.empty() ? std::string() : option + "::") + std::string(key);
  throw ConfigError(config_file_.empty() ? std::string("<config>") : config_file_, 0,
                    "missing required key '" + std::string(key) + "'" + where() +
                        " (set it in the config file or with " + option + " VALUE)");
}

const Value& ResourceFinder::single(const IniEntry& e) const {
  if (e.group || e.values.size() != 1) typeError(e, "one value");
  return e.values.get(0);
}

std::string ResourceFinder::getString(std::string_view key, const std::string& fallback) const {
  const IniEntry* e = entry(key);
  if (e == nullptr) return fallback;
  const Value& v = single(*e);
  if (!v.isString() && !v.isVocab()) typeError(*e, "a string");
  return v.asString();
}

double ResourceFinder::getDouble(std::string_view key, double fallback) const {
  const IniEntry* e = entry(key);
  if (e == nullptr) return fallback;
  const Value& v = single(*e);
  if (!v.isNumber()) typeError(*e, "a number");
  return v.asFloat64();
}

std::int64_t ResourceFinder::getInt(std::string_view key, std::int64_t fallback) const {
  const IniEntry* e = entry(key);
  if (e == nullptr) return fallback;
  const Value& v = single(*e);
  if (!v.isInteger()) typeError(*e, "an integer");
  return v.asInt64();
}

bool ResourceFinder::getBool(std::string_view key, bool fallback) const {
  const IniEntry* e = entry(key);
  if (e == nullptr) return fallback;
  if (!e->group && e->values.empty()) return true;  // a bare --flag
  const Value& v = single(*e);
  if (v.isBool()) return v.asBool();
  if (v.isInteger() && (v.asInt64() == 0 || v.asInt64() == 1)) return v.asInt64() == 1;
  typeError(*e, "true or false");
}

std::vector<double> ResourceFinder::getDoubles(std::string_view key, std::vector<double> fallback,
                                               int size) const {
  const IniEntry* e = entry(key);
  if (e == nullptr) return fallback;
  if (e->group) typeError(*e, "a list of numbers");
  const Bottle* items = &e->values;
  if (items->size() == 1 && items->get(0).isList()) items = items->get(0).asList();
  std::vector<double> out;
  for (const Value& v : items->items()) {
    if (!v.isNumber()) typeError(*e, "a list of numbers");
    out.push_back(v.asFloat64());
  }
  if (size >= 0 && out.size() != static_cast<std::size_t>(size)) {
    typeError(*e, std::to_string(size) + " numbers");
  }
  return out;
}

std::string ResourceFinder::requireString(std::string_view key) const {
  if (!check(key)) missing(key);
  return getString(key, {});
}

double ResourceFinder::requireDouble(std::string_view key) const {
  if (!check(key)) missing(key);
  return getDouble(key, 0.0);
}

std::int64_t ResourceFinder::requireInt(std::string_view key) const {
  if (!check(key)) missing(key);
  return getInt(key, 0);
}

std::vector<double> ResourceFinder::requireDoubles(std::string_view key, int size) const {
  if (!check(key)) missing(key);
  return getDoubles(key, {}, size);
}

void ResourceFinder::validateKeys(const std::vector<std::string>& known) const {
  for (const IniEntry& e : config_.entries()) {
    if (group_path_.empty() && is_reserved_top_key(e.key)) continue;
    if (std::find(known.begin(), known.end(), e.key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw ConfigError(e.origin.file, e.origin.line,
                      "unknown key '" + e.key + "'" + where() + did_you_mean(e.key, known) +
                          " (known keys: " + (list.empty() ? "none" : list) + ")");
  }
}

void ResourceFinder::validateGroup(std::string_view group,
                                   const std::vector<std::string>& known) const {
  findNestedResourceFinder(group).validateKeys(known);
}

}  // namespace vtloc::ports
