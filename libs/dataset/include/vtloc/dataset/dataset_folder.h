#pragma once
// Where datasets live. yarpdatadumper (YARP 3.12.3, DumpModule::configure) names the folder after
// its port (or --dir), with ':' '*' '?' '|' '>' '<' replaced by '_', nested at each '/', and
// appends "_00001", "_00002", ... when the folder exists already (unless --overwrite).
// yarpdataplayer takes every folder under the one it is given, at any depth, that holds both
// info.log and data.log.
#include <filesystem>
#include <string>
#include <vector>

namespace vtloc::dataset {

/// The relative folder for `port`: "/vtloc-simulator/cloud:o" -> "vtloc-simulator/cloud_o".
/// Throws std::invalid_argument for a name that would leave its root ("..", ".", empty parts).
std::filesystem::path port_folder(const std::string& port);

/// `root / name`, or the first of `name_00001`, `name_00002`, ... that does not exist yet.
std::filesystem::path unused_folder(const std::filesystem::path& root, const std::string& name);

/// Every folder under `root` (root included) holding info.log and data.log, sorted by path.
std::vector<std::filesystem::path> find_datasets(const std::filesystem::path& root);

}  // namespace vtloc::dataset
