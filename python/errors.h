// The module's exceptions: one ValueError subclass per input defect of the package
// (Tube_defect), all under TubeError, so `except TubeError` catches any bad mesh and
// `except NonManifoldEdgeError` one kind; CancelledError when the progress callback
// stops a run; ParameterizationError when a valid tube cannot be mapped.
#ifndef CYLINDRICAL_PYTHON_ERRORS_H
#define CYLINDRICAL_PYTHON_ERRORS_H

#include "common.h"

#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>

#include <string>

namespace cylindrical_python {

struct Defect_name
{
  SMP::Tube_defect defect;
  const char* enum_name; // as in Tubular_mesh_check.h: the `defect` attribute
  const char* class_name;
};

inline const Defect_name defect_names[] = {
  {SMP::Tube_defect::Empty_mesh, "Empty_mesh", "EmptyMeshError"},
  {SMP::Tube_defect::Not_triangle_mesh, "Not_triangle_mesh", "NotTriangleMeshError"},
  {SMP::Tube_defect::Invalid_face, "Invalid_face", "InvalidFaceError"},
  {SMP::Tube_defect::Duplicate_face, "Duplicate_face", "DuplicateFaceError"},
  {SMP::Tube_defect::Non_manifold_edge, "Non_manifold_edge", "NonManifoldEdgeError"},
  {SMP::Tube_defect::Non_manifold_vertex, "Non_manifold_vertex", "NonManifoldVertexError"},
  {SMP::Tube_defect::Inconsistent_orientation, "Inconsistent_orientation", "InconsistentOrientationError"},
  {SMP::Tube_defect::Non_finite_point, "Non_finite_point", "NonFinitePointError"},
  {SMP::Tube_defect::Multiple_components, "Multiple_components", "MultipleComponentsError"},
  {SMP::Tube_defect::Wrong_boundary_count, "Wrong_boundary_count", "WrongBoundaryCountError"},
  {SMP::Tube_defect::Boundary_too_short, "Boundary_too_short", "BoundaryTooShortError"},
  {SMP::Tube_defect::Not_genus_zero, "Not_genus_zero", "NotGenusZeroError"},
  {SMP::Tube_defect::Degenerate_face, "Degenerate_face", "DegenerateFaceError"},
  {SMP::Tube_defect::Isolated_vertex, "Isolated_vertex", "IsolatedVertexError"},
  {SMP::Tube_defect::Edge_joins_one_boundary, "Edge_joins_one_boundary", "EdgeJoinsOneBoundaryError"}};

constexpr std::size_t number_of_defects = sizeof(defect_names) / sizeof(defect_names[0]);

/// The exception classes, made once by `register_exceptions` (never freed: the module
/// lives as long as the interpreter).
struct Exception_classes
{
  PyObject* tube_error = nullptr;
  PyObject* defect[number_of_defects] = {};
  PyObject* cancelled = nullptr;
  PyObject* parameterization = nullptr;
};

inline Exception_classes& exception_classes()
{
  static Exception_classes classes;
  return classes;
}

inline const char* defect_enum_name(SMP::Tube_defect d)
{
  for(const Defect_name& n : defect_names)
    if(n.defect == d)
      return n.enum_name;
  return "None";
}

inline void register_exceptions(py::module_& m)
{
  Exception_classes& c = exception_classes();
  auto make = [&m](const char* name, PyObject* base, const char* doc) {
    const std::string full = std::string("cylindrical_parameterization.") + name;
    PyObject* cls = PyErr_NewExceptionWithDoc(full.c_str(), doc, base, nullptr);
    if(!cls)
      throw py::error_already_set();
    m.add_object(name, py::handle(cls)); // the module holds a reference; ours is leaked on purpose
    Py_INCREF(cls);
    return cls;
  };
  c.tube_error = make("TubeError", PyExc_ValueError,
                      "The input is not a valid tube. Attributes: defect (the Tube_defect name), "
                      "code (the package's error code), offenders (how many elements have the defect).");
  for(std::size_t i = 0; i < number_of_defects; ++i)
    c.defect[i] = make(defect_names[i].class_name, c.tube_error, "An input defect: see TubeError.");
  c.cancelled = make("CancelledError", PyExc_Exception, "The progress callback returned False: nothing was mapped.");
  c.parameterization = make("ParameterizationError", PyExc_RuntimeError,
                            "A valid tube could not be mapped (the message says why).");
}

/// The message the command-line tool prints for a failed check (after its own name).
inline std::string check_message(const SMP::Tube_check_result& check)
{
  return std::string(SMP::cylindrical_error_message(check.code)) + ": " + check.message;
}

/// Raises the defect's exception with the tool's message; call with the GIL held.
[[noreturn]] inline void raise_defect(const SMP::Tube_check_result& check)
{
  const Exception_classes& c = exception_classes();
  if(check.code == SMP::ERROR_OUT_OF_MEMORY)
  {
    PyErr_SetString(PyExc_MemoryError, check_message(check).c_str());
    throw py::error_already_set();
  }
  PyObject* cls = c.tube_error;
  for(std::size_t i = 0; i < number_of_defects; ++i)
    if(defect_names[i].defect == check.defect)
      cls = c.defect[i];
  py::object error = py::reinterpret_borrow<py::object>(cls)(check_message(check));
  error.attr("defect") = defect_enum_name(check.defect);
  error.attr("code") = static_cast<int>(check.code);
  error.attr("offenders") = check.number_of_offenders;
  PyErr_SetObject(cls, error.ptr());
  throw py::error_already_set();
}

[[noreturn]] inline void raise(PyObject* cls, const std::string& message)
{
  PyErr_SetString(cls, message.c_str());
  throw py::error_already_set();
}

[[noreturn]] inline void raise_value_error(const std::string& message) { raise(PyExc_ValueError, message); }

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_ERRORS_H
