#pragma once
// Typed, range-checked reads of module settings from a ResourceFinder (a group's or the top
// level's). A bad value throws a ConfigError located where the key was written: its file and
// line, or "<command line>", so every module reports configuration errors the same way.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vtloc/ports/resource_finder.h"

namespace vtloc::ports {

/// Throws ConfigError "<file>:<line>: [group] key problem" for `key` as found in `rf` (an empty
/// key names only the group; an empty group only the key).
[[noreturn]] void throw_setting_error(const ResourceFinder& rf, const std::string& group,
                                      const std::string& key, const std::string& problem);

class SettingsReader {
 public:
  /// `group` only names the place in error messages (rf is a group's nested finder, or the top).
  explicit SettingsReader(ResourceFinder rf, std::string group = "")
      : rf_(std::move(rf)), group_(std::move(group)) {}

  const ResourceFinder& finder() const { return rf_; }
  const std::string& group() const { return group_; }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw_setting_error(rf_, group_, key, problem);
  }

  double positive(const std::string& key, double fallback) const;      ///< finite, > 0
  double non_negative(const std::string& key, double fallback) const;  ///< finite, >= 0
  double in_range(const std::string& key, double fallback, double lo, double hi) const;
  double fraction(const std::string& key, double fallback) const {
    return in_range(key, fallback, 0.0, 1.0);
  }
  std::int64_t integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                       std::int64_t hi) const;
  /// One of `options`, else an error listing them.
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& options) const;
  /// Exactly fallback.size() finite numbers (a list "(a b c)" or "a b c").
  std::vector<double> finite_numbers(const std::string& key,
                                     const std::vector<double>& fallback) const;
  /// As finite_numbers(), each >= 0.
  std::vector<double> non_negative_numbers(const std::string& key,
                                           const std::vector<double>& fallback) const;
  /// A module's port prefix (`name`): leading '/' dropped, non-empty, without blanks.
  std::string port_prefix(const std::string& key, const std::string& fallback) const;

 private:
  ResourceFinder rf_;
  std::string group_;
};

}  // namespace vtloc::ports
