#pragma once
// `--ports /a --ports /b` as `--ports "/a /b"`: YARP's command line keeps only the last of a
// repeated option, the recorder wants them all.
#include <string>
#include <vector>

namespace vtloc::recorder {

/// `args` with every `--<option> VALUES...` (values up to the next `--`) merged into one
/// `--<option> "V1 V2 ..."` in the place of the first; unchanged when the option appears once
/// or never.
std::vector<std::string> merge_repeated_option(const std::vector<std::string>& args,
                                               const std::string& option);

}  // namespace vtloc::recorder
