#include "repeated_option.h"

namespace vtloc::recorder {

std::vector<std::string> merge_repeated_option(const std::vector<std::string>& args,
                                               const std::string& option) {
  const std::string flag = "--" + option;
  std::vector<std::string> out, values;
  std::size_t first = args.size(), count = 0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] != flag) {
      out.push_back(args[i]);
      continue;
    }
    ++count;
    if (first == args.size()) first = out.size();
    while (i + 1 < args.size() && args[i + 1].rfind("--", 0) != 0) values.push_back(args[++i]);
  }
  if (count < 2) return args;
  std::string joined;
  for (const std::string& v : values) {
    if (!joined.empty()) joined += ' ';
    joined += v;
  }
  out.insert(out.begin() + static_cast<long>(first), {flag, joined});
  return out;
}

}  // namespace vtloc::recorder
