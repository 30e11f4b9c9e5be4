#pragma once
// Where vtloc-viewer may write: only PNG files inside its output directory. A request is
// refused (std::invalid_argument with the reason) when it is empty, has control characters,
// does not end in .png, has a '..' component, is absolute but outside the directory, or would
// reach outside it through a symbolic link.
#include <filesystem>
#include <string>

namespace vtloc::viewer {

/// The absolute path for `request` (relative to `root`, or absolute inside it). `root` must be
/// canonical. With `create_dirs`, missing parent directories (inside `root`) are created.
std::filesystem::path resolve_output_path(const std::filesystem::path& root,
                                          const std::string& request, bool create_dirs);

}  // namespace vtloc::viewer
