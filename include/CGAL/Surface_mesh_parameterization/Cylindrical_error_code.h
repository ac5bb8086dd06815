// Error codes of the cylindrical parameterization package and their messages.
// The package returns CGAL's `Error_code` wherever one fits, and adds the few codes a
// tube needs (not a tube, degenerate input, cancelled, ...) as values of the same type,
// so `SMP::parameterize()` and our parameterizers share one return type. The package's
// codes count down from 15, the top of the enumeration's range (CGAL's list holds 0 to 9
// and would grow upward), and their messages come from our own function: CGAL 5.5's
// `get_error_message` is off by one for codes 4 to 8 and knows none of ours. The test
// suite checks that CGAL's list still ends below the package's codes.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ERROR_CODE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ERROR_CODE_H

#include <CGAL/Surface_mesh_parameterization/Error_code.h>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationEnums
/// The package's code: the input is not a topological cylinder (not manifold, not one
/// component, not two boundary loops, or not genus 0); the check result says which.
/// The package's codes are values of CGAL's `Error_code` past CGAL's own list, counted
/// down from 15, the top of the enumeration's range.
constexpr Error_code ERROR_NOT_A_TUBE = static_cast<Error_code>(15);

/// \ingroup PkgCylindricalParameterizationEnums
/// The package's code: the input has non-finite coordinates or zero-area faces.
constexpr Error_code ERROR_DEGENERATE_INPUT = static_cast<Error_code>(14);

/// \ingroup PkgCylindricalParameterizationEnums
/// The package's code: the progress callback asked to stop; the output maps were left untouched.
constexpr Error_code ERROR_CANCELLED = static_cast<Error_code>(13);

/// \ingroup PkgCylindricalParameterizationEnums
/// The package's code: the input has an interior edge joining two vertices of one boundary; it cannot be
/// mapped without a fold. `repair_tubular_mesh()` splits such edges.
constexpr Error_code ERROR_EDGE_JOINS_ONE_BOUNDARY = static_cast<Error_code>(12);

/// \ingroup PkgCylindricalParameterizationEnums
/// The package's code: the computation ran out of memory.
constexpr Error_code ERROR_OUT_OF_MEMORY = static_cast<Error_code>(11);

/// \ingroup PkgCylindricalParameterizationEnums
/// \brief returns a short message for any code of CGAL's list or of this package
/// ("Unknown error" for any other value).
inline const char* cylindrical_error_message(Error_code code)
{
  switch(static_cast<int>(code))
  {
    case OK: return "Success";
    case ERROR_EMPTY_MESH: return "Input mesh is empty";
    case ERROR_NON_TRIANGULAR_MESH: return "Input mesh is not a triangle mesh";
    case ERROR_NO_TOPOLOGICAL_DISC: return "Input mesh is not a topological disc";
    case ERROR_NO_TOPOLOGICAL_BALL: return "Input mesh is not a topological ball";
    case ERROR_BORDER_TOO_SHORT: return "A boundary has fewer than 3 vertices";
    case ERROR_NON_CONVEX_BORDER: return "The border is not convex";
    case ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: return "Cannot solve the linear system";
    case ERROR_NO_1_TO_1_MAPPING: return "Parameterization failed: no one-to-one mapping";
    case ERROR_WRONG_PARAMETER: return "A method received an unexpected parameter";
    case ERROR_NOT_A_TUBE: return "Input mesh is not a tube (a sphere with two holes)";
    case ERROR_DEGENERATE_INPUT: return "Input mesh has degenerate faces or non-finite coordinates";
    case ERROR_CANCELLED: return "Cancelled by the progress callback";
    case ERROR_EDGE_JOINS_ONE_BOUNDARY: return "An interior edge joins two vertices of one boundary";
    case ERROR_OUT_OF_MEMORY: return "Out of memory";
    default: return "Unknown error";
  }
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ERROR_CODE_H
