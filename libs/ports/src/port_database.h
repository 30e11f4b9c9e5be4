#pragma once
// The name server's port database (yarpserver's --portdb): every registration with its
// properties, so that a restarted server still knows the ports that were running. A text file,
// one Bottle per record: name host port carrier (key value...)...; written whole to a temporary
// file that is then renamed over the old one, so a crash mid-write leaves the previous version.
#include <filesystem>
#include <vector>

#include "name_registry.h"

namespace vtloc::ports {

void save_port_database(const std::filesystem::path& file,
                        const std::vector<NameRegistry::Saved>& records);
/// The records of `file` (none if it does not exist); std::runtime_error naming file:line for a
/// line that is not a record.
std::vector<NameRegistry::Saved> load_port_database(const std::filesystem::path& file);

}  // namespace vtloc::ports
