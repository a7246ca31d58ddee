// Export of projected boxes for ParaView: a legacy-format VTK unstructured grid with one
// hexahedron per box (a quad at z = 0 for two axes) and the types as cell data.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "projection.hpp"

namespace singplot {

/// Writes the boxes: 8 points per hexahedron (VTK_HEXAHEDRON, 12) or 4 per quad (VTK_QUAD, 9),
/// not shared between cells; cell data `type_code` (the deciding type's index in
/// known_types(), listed in the header comment; -1 for an unknown type) and one 0/1 field
/// `is_TYPE` per known type present, so a box of `all` can be filtered by any of its types.
void write_vtk(std::ostream& out, const std::vector<ProjectedBox>& boxes,
               const std::vector<Axis>& axes, const std::string& title);

/// The same into `path`; std::runtime_error when it cannot be written.
void write_vtk_file(const std::string& path, const std::vector<ProjectedBox>& boxes,
                    const std::vector<Axis>& axes, const std::string& title);

}  // namespace singplot
