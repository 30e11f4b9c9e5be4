#include "vtloc/ports/ini_command_line.h"

#include "vtloc/ports/errors.h"
#include "vtloc/ports/ini_error.h"
#include "vtloc/ports/log.h"

namespace vtloc::ports {
namespace {

[[noreturn]] void fail(std::size_t index, const std::string& problem) {
  throw ConfigError(kCommandLineOrigin, 0,
                    "argument " + std::to_string(index + 1) + ": " + problem);
}

void append_argument(Bottle& values, const std::string& arg, std::size_t index) {
  const bool structured =
      !arg.empty() && std::string("({\"[").find(arg.front()) != std::string::npos;
  if (!structured && arg.find_first_of(" \t\r\n") != std::string::npos) {
    values.addString(arg);
    return;
  }
  if (arg.empty()) {
    values.addString("");
    return;
  }
  try {
    values.append(Bottle::fromString(arg));
  } catch (const ParseError& e) {
    fail(index, "bad value '" + arg + "': " + e.what());
  }
}

// The property that `--a::b::key` writes into, and the final key.
IniProperty& target(IniProperty& top, std::string& key, std::size_t index) {
  IniProperty* where = &top;
  for (std::size_t sep = key.find("::"); sep != std::string::npos; sep = key.find("::")) {
    const std::string group = key.substr(0, sep);
    if (group.empty()) fail(index, "empty group name in --" + key);
    where = &where->group(group, {kCommandLineOrigin, 0});
    key = key.substr(sep + 2);
  }
  if (key.empty()) fail(index, "empty key name");
  return *where;
}

}  // namespace

IniProperty parse_command_line(const std::vector<std::string>& args,
                               const std::function<void(const std::string&)>& warn) {
  const auto say = [&warn](std::size_t index, const std::string& problem) {
    const std::string message =
        ConfigError(kCommandLineOrigin, 0, "argument " + std::to_string(index + 1) + ": " + problem)
            .what();
    if (warn) {
      warn(message);
    } else {
      log_warn(message);
    }
  };
  IniProperty top;
  std::size_t i = 0;
  for (; i < args.size() && !args[i].starts_with("--"); ++i) {
    say(i, "'" + args[i] + "' before the first --option is ignored (as YARP ignores it)");
  }
  while (i < args.size()) {
    std::string key = args[i].substr(2);
    const std::size_t option_index = i;
    Bottle values;
    for (++i; i < args.size() && !args[i].starts_with("--"); ++i) {
      if (key.empty()) {
        say(i, "'" + args[i] + "' after a bare '--' is ignored (as YARP ignores it)");
      } else {
        append_argument(values, args[i], i);
      }
    }
    if (key.empty()) continue;
    if (key.find('=') != std::string::npos) {
      say(option_index, "'--" + key + "' is the option '" + key +
                            "' with no value, as in YARP (write --key value)");
    }
    IniProperty& where = target(top, key, option_index);
    where.put(key, std::move(values), {kCommandLineOrigin, 0});
  }
  return top;
}

}  // namespace vtloc::ports
