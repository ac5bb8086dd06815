// The Python module cylindrical_parameterization: the package's map of a tube onto the
// cylinder, its input check, map checker and geometry images, on NumPy arrays. The one
// translation unit of the module (CGAL and Eigen compile slowly); each part is a header
// of its own.
#include "checks.h"
#include "errors.h"
#include "mapping.h"
#include "sampling.h"

#include <pybind11/stl.h>

namespace cp = cylindrical_python;
using namespace pybind11::literals;

PYBIND11_MODULE(cylindrical_parameterization, m)
{
  m.doc() = "Maps tubular triangle meshes (spheres with two holes) onto the cylinder "
            "(the CGAL package Cylindrical parameterization).";
  cp::register_exceptions(m);

  cp::py::class_<cp::Python_map>(m, "CylindricalMap",
                                 "The map of parameterize(): uv (n, 2), corner_uv (m, 3, 2), turns (m, 3), "
                                 "height, report, and the vertices and faces mapped.")
    .def_readonly("uv", &cp::Python_map::uv, "(u, v) per vertex, u in [0, 1), v in [0, height]")
    .def_readonly("corner_uv", &cp::Python_map::corner_uv,
                  "(u, v) per face corner, u lifted along the face (continuous across the seam), as the OBJ's vt")
    .def_readonly("turns", &cp::Python_map::turns, "turns of the halfedge from corner j to corner j+1 of each face")
    .def_readonly("height", &cp::Python_map::height, "the cylinder's height (radius 1)")
    .def_readonly("report", &cp::Python_map::report, "measures, height mode, phase seconds (the tool's --stats-json)")
    .def_readonly("vertices", &cp::Python_map::vertices, "the vertices mapped: the input's, or the repaired mesh's")
    .def_readonly("faces", &cp::Python_map::faces, "the faces mapped: the input's, or the repaired mesh's")
    .def("__repr__", [](const cp::Python_map& r) {
      return "<CylindricalMap of " + std::to_string(cp::py::len(r.uv)) + " vertices, height " +
             std::string(cp::py::repr(cp::py::float_(r.height))) + ">";
    });

  cp::py::class_<cp::Tube_check>(m, "TubeCheck", "The verdict of check_tube().")
    .def_readonly("ok", &cp::Tube_check::ok)
    .def_readonly("message", &cp::Tube_check::message)
    .def_readonly("defect", &cp::Tube_check::defect, "the Tube_defect name, 'None' for a tube")
    .def_readonly("code", &cp::Tube_check::code)
    .def_readonly("repairable", &cp::Tube_check::repairable, "parameterize() repairs it (repair=True)")
    .def_readonly("offenders", &cp::Tube_check::offenders)
    .def_readonly("boundaries", &cp::Tube_check::boundaries)
    .def_readonly("components", &cp::Tube_check::components)
    .def_readonly("euler_characteristic", &cp::Tube_check::euler_characteristic)
    .def("__bool__", [](const cp::Tube_check& c) { return c.ok; })
    .def("__repr__", [](const cp::Tube_check& c) { return "<TubeCheck " + c.defect + ": " + c.message + ">"; });

  cp::py::class_<cp::Map_check>(m, "MapCheck", "The verdict of check_map().")
    .def_readonly("ok", &cp::Map_check::ok)
    .def_readonly("message", &cp::Map_check::message)
    .def_readonly("non_positive_faces", &cp::Map_check::non_positive_faces)
    .def_readonly("total_area", &cp::Map_check::total_area)
    .def("__bool__", [](const cp::Map_check& c) { return c.ok; })
    .def("__repr__", [](const cp::Map_check& c) { return "<MapCheck " + c.message + ">"; });

  m.def("parameterize", &cp::parameterize, "vertices"_a, "faces"_a, "method"_a = "progressive",
        "height"_a = "optimal", cp::py::kw_only(), "refresh_factor"_a = 1.5, "start_boundary"_a = cp::py::none(),
        "angle_origin"_a = cp::py::none(), "threads"_a = cp::py::none(), "progress"_a = cp::py::none(),
        "weights"_a = "mean-value", "repair"_a = true,
        "Maps the tube (vertices (n, 3) float, faces (m, 3) integer) onto the cylinder; the defaults are the "
        "command-line tool's. height: a number, 'auto' (conformal modulus) or 'optimal'. progress: called with "
        "the fraction done (progressive method), returns False to cancel (CancelledError). Raises a TubeError "
        "subclass for an input defect, ValueError for bad arrays or options.");
  m.def("check_tube", &cp::check_tube, "vertices"_a, "faces"_a,
        "The package's input check, without repair: a TubeCheck (ok, message, defect, ...).");
  m.def("check_map", &cp::check_map, "vertices"_a, "faces"_a, "result"_a,
        "Checks every invariant of a valid map on result.uv and result.turns: a MapCheck.");
  m.def("geometry_image", &cp::geometry_image, "vertices"_a, "faces"_a, "result"_a, "nu"_a, "nv"_a,
        "attributes"_a = cp::py::none(),
        "Samples the map on the nu x nv grid (u = i/(nu-1), v = h j/(nv-1)): a dict of (nv, nu, c) float32 "
        "arrays, 'positions', 'normals' and one per attribute (dict name -> (n,) or (n, k) array).");
}
