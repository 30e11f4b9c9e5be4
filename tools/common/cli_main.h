#pragma once
// The main() of a command-line tool: --help or -h anywhere prints the help and exits 0;
// otherwise `run` does the work and its return value is the exit code; an exception becomes one
// line "program: reason" on stderr (newlines folded) and exit code 2.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

namespace vtloc::cli {

template <class Run>
int tool_main(const char* program, const char* help, int argc, char** argv, Run&& run) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      std::cout << help;
      return 0;
    }
  }
  try {
    return run();
  } catch (const std::exception& e) {
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    std::cerr << program << ": " << what << "\n";
    return 2;
  }
}

}  // namespace vtloc::cli
