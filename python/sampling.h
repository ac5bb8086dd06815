// geometry_image(): the map sampled on the nu x nv grid of the cylinder, with the
// package's geometry image, normal map and attribute images (one located map for all).
// Images come back as (nv, nu, c) float32 arrays, row j at v = h j / (nv - 1), as the
// package lays them out, so no pixel is copied.
#ifndef CYLINDRICAL_PYTHON_SAMPLING_H
#define CYLINDRICAL_PYTHON_SAMPLING_H

#include "checks.h"

#include <CGAL/Surface_mesh_parameterization/Cylindrical_attribute_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>

namespace cylindrical_python {

/// The channels of one vertex of an (n, k) table, as the attribute image reads them.
struct Attribute_row
{
  const double* values;
  std::size_t k;
  std::size_t size() const { return k; }
  double operator[](std::size_t c) const { return values[c]; }
};

/// A readable property map: vertex -> its row of the table.
struct Attribute_map
{
  using key_type = Mesh::Vertex_index;
  using value_type = Attribute_row;
  using reference = Attribute_row;
  using category = boost::readable_property_map_tag;
  const std::vector<double>* table;
  std::size_t k;
  friend Attribute_row get(const Attribute_map& m, key_type v) { return {m.table->data() + m.k * v.idx(), m.k}; }
};

inline py::dict geometry_image(const py::object& vertices, const py::object& faces, const Python_map& result,
                               int nu, int nv, const py::object& attributes)
{
  if(nu < 2 || nv < 2 || nu > 1 << 15 || nv > 1 << 15)
    raise_value_error("nu and nv take whole numbers from 2 to 32768");
  const Soup soup = read_soup(vertices, faces);
  const py::ssize_t n = static_cast<py::ssize_t>(soup.points.size());
  // every table read, shaped and named, before any work
  std::vector<std::string> names;
  std::vector<std::vector<double>> tables;
  std::vector<std::size_t> channels;
  if(!attributes.is_none())
  {
    if(!py::isinstance<py::dict>(attributes))
      raise_value_error("attributes must be a dict: name -> (n,) or (n, k) array");
    for(const auto& item : py::reinterpret_borrow<py::dict>(attributes))
    {
      if(!py::isinstance<py::str>(item.first))
        raise_value_error("attribute names must be strings");
      const std::string name = item.first.cast<std::string>();
      if(name == "positions" || name == "normals")
        raise_value_error("an attribute cannot be called '" + name + "': the image has its own");
      py::object values = py::reinterpret_borrow<py::object>(item.second);
      if(py::isinstance<py::array>(values) && py::reinterpret_borrow<py::array>(values).ndim() == 1)
        values = values.attr("reshape")(-1, 1);
      const std::string what = "attributes['" + name + "']";
      const py::ssize_t k = py::isinstance<py::array>(values) && py::reinterpret_borrow<py::array>(values).ndim() == 2
                              ? py::reinterpret_borrow<py::array>(values).shape(1) : 1;
      if(k < 1)
        raise_value_error(what + " has no channels");
      names.push_back(name);
      tables.push_back(read_real_matrix(values, n, k, what.c_str()));
      channels.push_back(static_cast<std::size_t>(k));
    }
  }
  Mesh mesh;
  UV_map uvmap;
  Turns_map turns;
  load_mapped_tube(soup, result, mesh, uvmap, turns);

  SMP::Cylindrical_map_check check;
  SMP::Cylindrical_geometry_image image;
  std::vector<float> normals;
  std::vector<SMP::Cylindrical_attribute_image> sampled(tables.size());
  {
    py::gil_scoped_release release;
    // point location needs a valid map: an edited one is refused, not sampled
    check = run_checker(mesh, uvmap, turns, result.height);
    if(check.valid)
    {
      const SMP::Cylindrical_point_location<Mesh> locator(mesh, uvmap, turns, result.height);
      SMP::make_cylindrical_geometry_image(locator, nu, nv, image);
      normals = SMP::geometry_image_normals(image);
      for(std::size_t a = 0; a < tables.size(); ++a)
        SMP::make_cylindrical_attribute_image(mesh, locator, Attribute_map{&tables[a], channels[a]}, nu, nv,
                                              sampled[a]);
    }
  }
  if(!check.valid)
    raise_value_error("the map is not valid: " + check.message);
  py::dict images;
  images["positions"] = to_numpy(std::move(image.positions), {nv, nu, 3});
  images["normals"] = to_numpy(std::move(normals), {nv, nu, 3});
  for(std::size_t a = 0; a < names.size(); ++a)
    images[py::str(names[a])] =
      to_numpy(std::move(sampled[a].values), {nv, nu, static_cast<py::ssize_t>(channels[a])});
  return images;
}

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_SAMPLING_H
