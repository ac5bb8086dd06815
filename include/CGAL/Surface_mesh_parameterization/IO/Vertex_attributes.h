// Per-vertex arrays read with a mesh file (the point data of a VTK file, the extra vertex
// properties of a PLY file), kept by name in the mesh's vertex order, and turned into a
// property map for `make_cylindrical_attribute_image()`. The PLY properties come from
// CGAL's own PLY reader; the repair's midpoint vertices get the mean of their edge.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_VERTEX_ATTRIBUTES_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_VERTEX_ATTRIBUTES_H

#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>

#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
/// A per-vertex array of a mesh file: `components` numbers per vertex, vertex by vertex
/// in the order of `vertices(tm)`.
struct Vertex_attribute
{
  std::string name;          ///< the array's name in the file
  std::size_t components = 1; ///< 1 for a scalar, 3 for a 3-vector, ...
  std::vector<double> values; ///< `components` numbers per vertex

  /// the number of vertices it covers
  std::size_t size() const { return components == 0 ? 0 : values.size() / components; }
  /// the value of vertex `i`
  std::vector<double> value(std::size_t i) const
  {
    return std::vector<double>(values.begin() + components * i, values.begin() + components * (i + 1));
  }
};

/// \ingroup PkgCylindricalParameterizationIO
/// \brief the attribute named `name`, or null.
inline const Vertex_attribute* find_vertex_attribute(const std::vector<Vertex_attribute>& attributes,
                                                     const std::string& name)
{
  for(const Vertex_attribute& a : attributes)
    if(a.name == name)
      return &a;
  return nullptr;
}

/// \ingroup PkgCylindricalParameterizationIO
/// \brief the names of `attributes`, comma-separated, for messages ("none" if empty).
inline std::string vertex_attribute_names(const std::vector<Vertex_attribute>& attributes)
{
  std::string names;
  for(const Vertex_attribute& a : attributes)
    names += (names.empty() ? "" : ", ") + a.name;
  return names.empty() ? std::string("none") : names;
}

/// \ingroup PkgCylindricalParameterizationIO
/// \brief a property map from the vertices of `tm` to the values of `attribute`
/// (a `std::vector<double>` per vertex), for `make_cylindrical_attribute_image()`.
/// \pre `attribute.size() == num_vertices(tm)`, in the order of `vertices(tm)`
template <class TriangleMesh>
auto make_vertex_attribute_map(const TriangleMesh& tm, const Vertex_attribute& attribute)
{
  auto map = get(CGAL::dynamic_vertex_property_t<std::vector<double>>(), tm);
  std::size_t i = 0;
  for(auto v : vertices(tm))
    put(map, v, attribute.value(i++));
  return map;
}

#ifndef DOXYGEN_RUNNING
} // namespace IO
namespace internal {
namespace Cylindrical {

/// Extends every attribute to the vertices past `input_vertices` that the repair added
/// at edge midpoints: each gets the mean of the two neighbours whose midpoint it is.
template <class TriangleMesh>
void extend_attributes_to_split_vertices(const TriangleMesh& tm, std::size_t input_vertices,
                                         std::vector<IO::Vertex_attribute>& attributes)
{
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const std::size_t n = num_vertices(tm);
  if(n <= input_vertices || attributes.empty())
    return;
  std::vector<vertex_descriptor> order(vertices(tm).begin(), vertices(tm).end());
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(std::size_t i = 0; i < n; ++i)
    put(index, order[i], i);
  const auto vpm = get(CGAL::vertex_point, tm);
  for(IO::Vertex_attribute& a : attributes)
    a.values.resize(a.components * n, 0.0);
  for(std::size_t i = input_vertices; i < n; ++i)
  {
    const auto p = get(vpm, order[i]);
    std::vector<std::size_t> ring;
    for(auto w : CGAL::vertices_around_target(order[i], tm))
      if(get(index, w) < i) // an input vertex, or a midpoint already given its values
        ring.push_back(get(index, w));
    double best = std::numeric_limits<double>::infinity();
    std::size_t a0 = i, a1 = i;
    for(std::size_t x = 0; x < ring.size(); ++x)
      for(std::size_t y = x + 1; y < ring.size(); ++y)
      {
        const auto q = get(vpm, order[ring[x]]), r = get(vpm, order[ring[y]]);
        const double d = CGAL::square(CGAL::to_double(p.x()) - 0.5 * (CGAL::to_double(q.x()) + CGAL::to_double(r.x()))) +
                         CGAL::square(CGAL::to_double(p.y()) - 0.5 * (CGAL::to_double(q.y()) + CGAL::to_double(r.y()))) +
                         CGAL::square(CGAL::to_double(p.z()) - 0.5 * (CGAL::to_double(q.z()) + CGAL::to_double(r.z())));
        if(d < best)
        {
          best = d;
          a0 = ring[x];
          a1 = ring[y];
        }
      }
    for(IO::Vertex_attribute& a : attributes)
      for(std::size_t c = 0; c < a.components; ++c)
        a.values[a.components * i + c] = 0.5 * (a.values[a.components * a0 + c] + a.values[a.components * a1 + c]);
  }
}

/// The scalar vertex properties of a Surface_mesh read by CGAL's PLY reader as `v:NAME`,
/// of any of the PLY number types.
template <class Mesh>
bool copy_ply_property(const Mesh& mesh, const std::string& name, std::vector<double>& out)
{
  auto copy = [&](auto tag) {
    using T = decltype(tag);
    const auto found = mesh.template property_map<typename Mesh::Vertex_index, T>(name);
    if(!found.second)
      return false;
    out.clear();
    for(auto v : mesh.vertices())
      out.push_back(static_cast<double>(found.first[v]));
    return true;
  };
  return copy(float()) || copy(double()) || copy(std::int8_t()) || copy(std::uint8_t()) || copy(std::int16_t()) ||
         copy(std::uint16_t()) || copy(std::int32_t()) || copy(std::uint32_t());
}

} // namespace Cylindrical
} // namespace internal
namespace IO {
#endif

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief reads the vertex properties of the PLY file `path` beyond `x y z` as
/// attributes: each scalar property is one, and the properties `NAME_x NAME_y NAME_z`
/// (or `NAME_0 ... NAME_k`) also form the vector attribute `NAME`; `nx ny nz` form
/// `normal`. Returns false (and leaves `attributes` empty) when the file cannot be read
/// as a mesh or holds another number of vertices than `vertex_count`.
inline bool read_PLY_vertex_attributes(const std::string& path, std::size_t vertex_count,
                                       std::vector<Vertex_attribute>& attributes)
{
  attributes.clear();
  using Mesh = CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3>;
  Mesh mesh;
  std::ifstream in(path, std::ios::binary);
  if(!in || !CGAL::IO::read_PLY(in, mesh) || mesh.number_of_vertices() != vertex_count)
    return false;
  std::vector<Vertex_attribute> scalars;
  for(const std::string& property : mesh.properties<Mesh::Vertex_index>())
  {
    if(property.size() < 3 || property.compare(0, 2, "v:") != 0 || property == "v:point" ||
       property == "v:connectivity" || property == "v:removed")
      continue;
    Vertex_attribute a;
    a.name = property.substr(2);
    if(property == "v:normal")
    {
      auto normals = mesh.property_map<Mesh::Vertex_index, CGAL::Simple_cartesian<double>::Vector_3>(property);
      if(!normals.second)
        continue;
      a.components = 3;
      for(auto v : mesh.vertices())
        for(int c = 0; c < 3; ++c)
          a.values.push_back(normals.first[v][c]);
      attributes.push_back(a);
      continue;
    }
    if(Surface_mesh_parameterization::internal::Cylindrical::copy_ply_property(mesh, property, a.values))
      scalars.push_back(a);
  }
  // the file's order, as CGAL keeps it, then the vectors formed by name suffixes
  attributes.insert(attributes.begin(), scalars.begin(), scalars.end());
  std::map<std::string, std::vector<const Vertex_attribute*>> groups;
  for(const Vertex_attribute& a : scalars)
  {
    const std::size_t cut = a.name.rfind('_');
    if(cut == std::string::npos || cut == 0)
      continue;
    groups[a.name.substr(0, cut)].push_back(&a);
  }
  for(const auto& [stem, members] : groups)
  {
    static const std::vector<std::vector<std::string>> suffixes{{"x", "y", "z"}, {"0", "1", "2", "3", "4", "5", "6", "7", "8"}};
    for(const auto& names : suffixes)
    {
      std::vector<const Vertex_attribute*> parts;
      for(const std::string& s : names)
      {
        const Vertex_attribute* part = find_vertex_attribute(scalars, stem + "_" + s);
        if(!part)
          break;
        parts.push_back(part);
      }
      if(parts.size() < 2 || find_vertex_attribute(attributes, stem))
        continue;
      Vertex_attribute v;
      v.name = stem;
      v.components = parts.size();
      v.values.resize(parts.size() * vertex_count);
      for(std::size_t i = 0; i < vertex_count; ++i)
        for(std::size_t c = 0; c < parts.size(); ++c)
          v.values[parts.size() * i + c] = parts[c]->values[i];
      attributes.push_back(v);
    }
  }
  return true;
}

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief `read_tubular_mesh()` that also reads the vertex attributes of a PLY file
/// (`read_PLY_vertex_attributes()`) into `attributes`, in the order of `vertices(tm)`;
/// the vertices the repair adds get the mean of their edge's ends. Other formats have
/// none. A PLY file whose properties cannot be read is `ERROR_EMPTY_MESH`.
template <class TriangleMesh>
Tubular_mesh_reading read_tubular_mesh_with_attributes(const std::string& path, TriangleMesh& tm,
                                                       std::vector<Vertex_attribute>& attributes, bool repair = true)
{
  attributes.clear();
  Tubular_mesh_reading result = read_tubular_mesh(path, tm, repair);
  if(!result.check.is_valid() ||
     Surface_mesh_parameterization::internal::Cylindrical::lower_case_extension(path) != "ply")
    return result;
  const std::size_t input_vertices = num_vertices(tm) - result.repaired_edges;
  if(!read_PLY_vertex_attributes(path, input_vertices, attributes))
  {
    clear(tm);
    result.check = Surface_mesh_parameterization::internal::Cylindrical::make_defect(
      ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
      "cannot read the vertex properties of '" + path + "' (CGAL's PLY reader fails on it, or it has unused vertices)");
    return result;
  }
  Surface_mesh_parameterization::internal::Cylindrical::extend_attributes_to_split_vertices(tm, input_vertices, attributes);
  return result;
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_VERTEX_ATTRIBUTES_H
