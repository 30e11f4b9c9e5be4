#pragma once
// Where a module may write on a peer's request (the viewer's snapshots, the localizer's
// recordings): only files of one extension inside its output directory. A request is refused
// (std::invalid_argument with the reason) when it is empty, has control characters, does not end
// in the extension, has a '..' component, is absolute but outside the directory, or would reach
// outside it through a symbolic link.
#include <filesystem>
#include <string>

#include "vtloc/ports/settings_reader.h"

namespace vtloc::ports {

/// The absolute path for `request` (relative to `root`, or absolute inside it). `root` must be
/// canonical. With `create_dirs`, missing parent directories (inside `root`) are created.
/// `extension` includes the dot (".png").
std::filesystem::path resolve_output_path(const std::filesystem::path& root,
                                          const std::string& request, bool create_dirs,
                                          const std::string& extension = ".png");

/// The output directory a module's setting `key` names (fallback when absent): created when
/// missing, returned canonical; an empty or unusable one is a setting error naming the key.
std::filesystem::path read_output_dir(const SettingsReader& settings, const std::string& key,
                                      const std::string& fallback = ".");

}  // namespace vtloc::ports
