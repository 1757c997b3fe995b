// OpenFAST HydroDyn input files as a source of members: the MEMBER JOINTS, the (circular) MEMBER
// CROSS-SECTION PROPERTIES and the MEMBERS tables, read as they are (columns found by their header
// names, so HydroDyn v2 and OpenFAST 3/4 layouts alike), the members with PropPot = TRUE (those
// modelled by potential flow) taken. Units: m.
#pragma once

#include <filesystem>

#include "meshes/substructure.hpp"

namespace meshes {

/// The potential-flow members of a HydroDyn file; InputError naming the file and line otherwise.
MembersGeometry read_hydrodyn_members(const std::filesystem::path& path);

}  // namespace meshes
