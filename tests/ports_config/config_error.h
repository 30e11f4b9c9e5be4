#pragma once
// Test helper: the message of the ConfigError that `f` throws, or "" if it throws none.
#include <string>

#include "vtloc/ports/ini_error.h"

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const vtloc::ports::ConfigError& e) {
    return e.what();
  }
  return "";
}
