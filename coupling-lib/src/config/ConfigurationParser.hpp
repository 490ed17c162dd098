#pragma once
// Turns a schema-valid configuration tree into the structs of Configuration.hpp.
#include "config/Diagnostics.hpp"

#include <libxml/tree.h>

namespace tether::config {

/// `root` must have passed validateAgainstSchema. Reports values the schema accepts but Tether
/// does not implement (e.g. IQN-IMVJ) and repeated singleton elements.
Configuration buildConfiguration(const xmlNode* root, const std::string& file,
                                 Diagnostics& diagnostics);

} // namespace tether::config
