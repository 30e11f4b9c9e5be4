#pragma once
// YARP's path.d: installed bundles (iCub, ...) adding their own search roots to ResourceFinder.

#include <filesystem>
#include <vector>

namespace vtloc::ports {

// The roots listed by the first existing <data_dir>/config/path.d (data_dirs in order; later
// path.d directories are not read, as YARP's nested search stops at the first). Every *.ini
// file in it, in name order, is read as one text:
//   [search BUNDLE]
//   path /PATH1 /PATH2
// and the `path` values of each BUNDLE named by `search` come out in that order. Unreadable
// or malformed files add nothing (YARP ignores them too).
std::vector<std::filesystem::path> path_d_roots(
    const std::vector<std::filesystem::path>& data_dirs);

}  // namespace vtloc::ports
