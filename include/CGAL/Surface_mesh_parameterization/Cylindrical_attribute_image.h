// Attribute images: any per-vertex quantity of a mapped tube (a scalar such as wall
// shear stress or thickness, or a fixed-size vector) sampled on the geometry-image grid
// with the same point location and barycentric weights as the positions, so the pixel
// (i, j) of every attribute image describes the same surface point as the geometry
// image's. The value type is told by `Cylindrical_attribute_traits`.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ATTRIBUTE_IMAGE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ATTRIBUTE_IMAGE_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_point_location.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief how an attribute value splits into channels: one for an arithmetic type,
/// three for a type with `x()`, `y()`, `z()` (CGAL's `Vector_3`, `Point_3`), `size()`
/// for a type with `size()` and `operator[]` (`std::array<double, k>`, `std::vector<double>`).
/// Specialize it for another value type.
template <class T, class = void>
struct Cylindrical_attribute_traits;

#ifndef DOXYGEN_RUNNING
template <class T>
struct Cylindrical_attribute_traits<T, std::enable_if_t<std::is_arithmetic<T>::value>>
{
  static std::size_t channels(const T&) { return 1; }
  static double component(const T& t, std::size_t) { return static_cast<double>(t); }
};

namespace internal {
namespace Cylindrical {
template <class T, class = void>
struct Has_xyz : std::false_type {};
template <class T>
struct Has_xyz<T, std::void_t<decltype(std::declval<const T&>().x()), decltype(std::declval<const T&>().z())>>
  : std::true_type {};
template <class T, class = void>
struct Is_indexable : std::false_type {};
template <class T>
struct Is_indexable<T, std::void_t<decltype(std::declval<const T&>().size()), decltype(std::declval<const T&>()[0])>>
  : std::true_type {};
} // namespace Cylindrical
} // namespace internal

template <class T>
struct Cylindrical_attribute_traits<T, std::enable_if_t<internal::Cylindrical::Has_xyz<T>::value>>
{
  static std::size_t channels(const T&) { return 3; }
  static double component(const T& t, std::size_t c)
  {
    return CGAL::to_double(c == 0 ? t.x() : (c == 1 ? t.y() : t.z()));
  }
};

template <class T>
struct Cylindrical_attribute_traits<T, std::enable_if_t<internal::Cylindrical::Is_indexable<T>::value &&
                                                        !internal::Cylindrical::Has_xyz<T>::value>>
{
  static std::size_t channels(const T& t) { return static_cast<std::size_t>(t.size()); }
  static double component(const T& t, std::size_t c) { return CGAL::to_double(t[c]); }
};
#endif

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief a per-vertex attribute sampled on the `nu x nv` grid of a geometry image:
/// sample `(i, j)` at `u = i/(nu-1)`, `v = h j/(nv-1)`, row by row, `channels` floats
/// per sample, so channel `c` of sample `(i, j)` is `values[channels * (i + nu j) + c]`.
struct Cylindrical_attribute_image
{
  int nu = 0;                ///< columns, the last one repeating the first
  int nv = 0;                ///< rows, from `v = 0` to `v = h`
  double height = 0;         ///< the cylinder's height `h`
  std::size_t channels = 0;  ///< floats per sample
  std::vector<float> values; ///< `channels * nu * nv` floats, row by row

  /// channel `c` of sample `(i, j)`
  float value(int i, int j, std::size_t c = 0) const
  {
    return values[channels * (static_cast<std::size_t>(i) + static_cast<std::size_t>(nu) * j) + c];
  }
};

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief samples the per-vertex attribute `values` of `tm` on the `nu x nv` grid of the
/// located map `locator` into `image`: each sample is the barycentric combination of the
/// values at the corners of the face containing it, with the weights of the geometry
/// image's position at that sample. An attribute equal to a coordinate of the vertex
/// point gives that channel of the geometry image to the last bit.
///
/// \tparam VertexValueMap a `ReadablePropertyMap`, key `vertex_descriptor`, its value
///         split by `Cylindrical_attribute_traits`
/// \param tm the tube `locator` was built from (unchanged since)
/// \param locator the located map
/// \param values the attribute of every vertex
/// \param nu the number of columns, the last repeating the first
/// \param nv the number of rows
/// \param image the result; its storage is reused
/// \pre `nu >= 2`, `nv >= 2`; every vertex has the same number of channels
template <class TriangleMesh, class VertexPointMap, class VertexValueMap>
void make_cylindrical_attribute_image(const TriangleMesh& tm,
                                      const Cylindrical_point_location<TriangleMesh, VertexPointMap>& locator,
                                      VertexValueMap values, int nu, int nv, Cylindrical_attribute_image& image)
{
  CGAL_precondition(nu >= 2 && nv >= 2);
  using Value = typename boost::property_traits<VertexValueMap>::value_type;
  using Traits = Cylindrical_attribute_traits<Value>;
  const auto& mesh = locator.tube_mesh();
  const auto& face_descriptors = locator.face_descriptors();

  // The values by the locator's vertex numbering, found through the faces' corners
  // (source(halfedge(f)), target(halfedge(f)), target(next(halfedge(f))), as located).
  std::size_t channels = 0;
  std::vector<double> table;
  for(std::size_t f = 0; f < face_descriptors.size(); ++f)
  {
    const auto h = halfedge(face_descriptors[f], tm);
    const std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 3> corners{
      {source(h, tm), target(h, tm), target(next(h, tm), tm)}};
    for(int c = 0; c < 3; ++c)
    {
      const auto vd = corners[c];
      const Value value = get(values, vd);
      if(table.empty())
      {
        channels = Traits::channels(value);
        table.assign(channels * mesh.points.size(), 0.0);
      }
      CGAL_precondition(Traits::channels(value) == channels);
      const std::size_t base = channels * static_cast<std::size_t>(mesh.faces[f][c]);
      for(std::size_t a = 0; a < channels; ++a)
        table[base + a] = Traits::component(value, a);
    }
  }

  image.nu = nu;
  image.nv = nv;
  image.height = locator.height();
  image.channels = channels;
  image.values.assign(channels * static_cast<std::size_t>(nu) * nv, 0.f);
  internal::Cylindrical::for_each_grid_sample(
    locator, nu, nv, [&](std::size_t k, const internal::Cylindrical::Lifted_location& l) {
      if(l.face < 0)
        return;
      const auto& t = mesh.faces[l.face];
      const auto& b = l.barycentric;
      // the order of `surface_point()`, so a coordinate gives the position bit for bit
      for(std::size_t a = 0; a < channels; ++a)
        image.values[channels * k + a] = static_cast<float>(
          b[0] * table[channels * t[0] + a] + b[1] * table[channels * t[1] + a] + b[2] * table[channels * t[2] + a]);
    });
}

/// \ingroup PkgCylindricalParameterizationSampling
///
/// \brief the attribute image of `values` on the `nu x nv` grid of the located map.
/// \pre `nu >= 2`, `nv >= 2`
template <class TriangleMesh, class VertexPointMap, class VertexValueMap>
Cylindrical_attribute_image
make_cylindrical_attribute_image(const TriangleMesh& tm,
                                 const Cylindrical_point_location<TriangleMesh, VertexPointMap>& locator,
                                 VertexValueMap values, int nu, int nv)
{
  Cylindrical_attribute_image image;
  make_cylindrical_attribute_image(tm, locator, values, nu, nv, image);
  return image;
}

} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_CYLINDRICAL_ATTRIBUTE_IMAGE_H
