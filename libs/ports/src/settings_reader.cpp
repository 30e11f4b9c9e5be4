#include "vtloc/ports/settings_reader.h"

#include <cmath>
#include <cstdio>

#include "vtloc/ports/ini_error.h"

namespace vtloc::ports {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace

void throw_setting_error(const ResourceFinder& rf, const std::string& group, const std::string& key,
                         const std::string& problem) {
  std::string file = rf.configFile().empty() ? "<command line>" : rf.configFile();
  int line = 0;
  if (const IniEntry* e = key.empty() ? nullptr : rf.property().lookup(key)) {
    file = e->origin.file;
    line = e->origin.line;
  }
  std::string where = group.empty() ? key : "[" + group + "]";
  if (!group.empty() && !key.empty()) where += " " + key;
  throw ConfigError(file, line, where.empty() ? problem : where + " " + problem);
}

double SettingsReader::positive(const std::string& key, double fallback) const {
  const double v = rf_.getDouble(key, fallback);
  if (!(v > 0) || !std::isfinite(v)) fail(key, "must be > 0, got " + num(v));
  return v;
}

double SettingsReader::non_negative(const std::string& key, double fallback) const {
  const double v = rf_.getDouble(key, fallback);
  if (!(v >= 0) || !std::isfinite(v)) fail(key, "must be >= 0, got " + num(v));
  return v;
}

double SettingsReader::in_range(const std::string& key, double fallback, double lo,
                                double hi) const {
  const double v = rf_.getDouble(key, fallback);
  if (!(v >= lo && v <= hi))
    fail(key, "must be in [" + num(lo) + ", " + num(hi) + "], got " + num(v));
  return v;
}

std::int64_t SettingsReader::integer(const std::string& key, std::int64_t fallback, std::int64_t lo,
                                     std::int64_t hi) const {
  const std::int64_t v = rf_.getInt(key, fallback);
  if (v < lo || v > hi)
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  return v;
}

std::string SettingsReader::choice(const std::string& key, const std::string& fallback,
                                   const std::vector<std::string>& options) const {
  const std::string v = rf_.getString(key, fallback);
  std::string list;
  for (const auto& o : options) {
    if (o == v) return v;
    list += (list.empty() ? "" : ", ") + o;
  }
  fail(key, "must be one of " + list + ", got '" + v + "'");
}

std::vector<double> SettingsReader::finite_numbers(const std::string& key,
                                                   const std::vector<double>& fallback) const {
  const std::vector<double> v = rf_.getDoubles(key, fallback, static_cast<int>(fallback.size()));
  for (double x : v)
    if (!std::isfinite(x))
      fail(key, "must be " + std::to_string(fallback.size()) + " finite numbers");
  return v;
}

std::vector<double> SettingsReader::non_negative_numbers(
    const std::string& key, const std::vector<double>& fallback) const {
  const std::vector<double> v = rf_.getDoubles(key, fallback, static_cast<int>(fallback.size()));
  for (double x : v)
    if (!(x >= 0) || !std::isfinite(x))
      fail(key, "must be " + std::to_string(fallback.size()) + " numbers >= 0");
  return v;
}

std::string SettingsReader::port_prefix(const std::string& key, const std::string& fallback) const {
  std::string name = rf_.getString(key, fallback);
  while (!name.empty() && name.front() == '/') name.erase(name.begin());
  if (name.empty() || name.find_first_of(" \t\n") != std::string::npos)
    fail(key, "must be a non-empty port name without spaces");
  return name;
}

}  // namespace vtloc::ports
