// check_tube() and check_map(): the package's input check and map checker on arrays.
// Both answer with a verdict object instead of raising (bad arrays still raise
// ValueError), and check_map() checks the arrays given, so an edited map is checked too.
#ifndef CYLINDRICAL_PYTHON_CHECKS_H
#define CYLINDRICAL_PYTHON_CHECKS_H

#include "arrays.h"
#include "mapping.h"
#include "mesh_maps.h"

#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>

namespace cylindrical_python {

/// What check_tube() says: as Tube_check_result, the defect by its enum name.
struct Tube_check
{
  bool ok = true;
  std::string message, defect;
  int code = 0;
  bool repairable = false;
  std::size_t offenders = 0, boundaries = 0, components = 0;
  long euler_characteristic = 0;
};

inline Tube_check check_tube(const py::object& vertices, const py::object& faces)
{
  const Soup soup = read_soup(vertices, faces);
  SMP::Tube_check_result r;
  {
    py::gil_scoped_release release;
    Mesh mesh;
    r = SMP::tubular_mesh_from_polygon_soup(soup.points, soup.triangles, mesh, false).check;
  }
  Tube_check c;
  c.ok = r.is_valid();
  c.message = r.message;
  c.defect = defect_enum_name(r.defect);
  c.code = static_cast<int>(r.code);
  c.repairable = r.is_repairable();
  c.offenders = c.ok ? 0 : r.number_of_offenders;
  c.boundaries = r.number_of_boundaries;
  c.components = r.number_of_components;
  c.euler_characteristic = r.euler_characteristic;
  return c;
}

/// A mesh built from arrays that must be a tube as given (a repaired result's arrays are).
inline void build_tube(const Soup& soup, Mesh& mesh)
{
  SMP::Tube_check_result check;
  {
    py::gil_scoped_release release;
    check = SMP::tubular_mesh_from_polygon_soup(soup.points, soup.triangles, mesh, false).check;
  }
  if(!check.is_valid())
    raise_defect(check);
}

/// The result's uv and turns, shaped for the mesh, into the mesh's maps.
inline void read_result_map(const Mesh& mesh, const Soup& soup, const Python_map& result, UV_map uvmap,
                            Turns_map turns)
{
  const py::ssize_t n = static_cast<py::ssize_t>(soup.points.size());
  const py::ssize_t m = static_cast<py::ssize_t>(soup.triangles.size());
  if(py::len(result.uv) != static_cast<std::size_t>(n) || py::len(result.turns) != static_cast<std::size_t>(m))
    raise_value_error("the map has " + std::to_string(py::len(result.uv)) + " vertices and " +
                      std::to_string(py::len(result.turns)) + " faces, the mesh " + std::to_string(n) + " and " +
                      std::to_string(m) + " (a repaired map is of result.vertices and result.faces)");
  const std::vector<double> uv = read_real_matrix(result.uv, n, 2, "result.uv");
  const std::vector<std::int64_t> k = read_integer_matrix(result.turns, m, 3, "result.turns");
  for(std::int64_t t : k)
    if(t < -(1 << 30) || t > (1 << 30))
      raise_value_error("result.turns holds " + std::to_string(t) + ", not a number of turns");
  put_map_arrays(mesh, soup, uv, k, uvmap, turns);
}

/// The tube of the arrays with `result`'s map in its new maps `uvmap` and `turns`.
inline void load_mapped_tube(const Soup& soup, const Python_map& result, Mesh& mesh, UV_map& uvmap, Turns_map& turns)
{
  build_tube(soup, mesh);
  uvmap = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  read_result_map(mesh, soup, result, uvmap, turns);
}

struct Map_check
{
  bool ok = true;
  std::string message;
  std::size_t non_positive_faces = 0;
  double total_area = 0;
};

/// The checker on a mesh whose maps are filled; no GIL needed.
inline SMP::Cylindrical_map_check run_checker(const Mesh& mesh, UV_map uvmap, Turns_map turns, double height)
{
  return SMP::check_cylindrical_parameterization(mesh, lowest_border_halfedge(mesh, uvmap), uvmap, turns, height);
}

inline Map_check check_map(const py::object& vertices, const py::object& faces, const Python_map& result)
{
  const Soup soup = read_soup(vertices, faces);
  Mesh mesh;
  UV_map uvmap;
  Turns_map turns;
  load_mapped_tube(soup, result, mesh, uvmap, turns);
  SMP::Cylindrical_map_check r;
  {
    py::gil_scoped_release release;
    r = run_checker(mesh, uvmap, turns, result.height);
  }
  return {r.valid, r.message, r.non_positive_faces, r.total_area};
}

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_CHECKS_H
