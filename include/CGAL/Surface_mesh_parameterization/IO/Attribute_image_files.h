// Files of attribute images: PFM with the rows and columns of the geometry image's PFM
// (one channel for a scalar, three for a 3-vector), and a PNG of one channel through a
// perceptually ordered colour map, to look at a sampled array as a picture.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATTRIBUTE_IMAGE_FILES_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATTRIBUTE_IMAGE_FILES_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_attribute_image.h>
#include <CGAL/Surface_mesh_parameterization/IO/Geometry_image_files.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/PNG_encoder.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes `image` as PFM: `Pf` (grey) for one channel, `PF` (colour) for three,
/// width `nu`, height `nv`, little-endian floats; the first stored row is `v = 0`, the
/// first column `u = 0`, as `write_geometry_image_PFM()`.
/// \return false without writing anything for another number of channels; else `os.good()`
inline bool write_attribute_image_PFM(std::ostream& os, const Cylindrical_attribute_image& image)
{
  if(image.channels != 1 && image.channels != 3)
    return false;
  const std::uint32_t probe = 1;
  unsigned char first_byte;
  std::memcpy(&first_byte, &probe, 1);
  os << (image.channels == 1 ? "Pf\n" : "PF\n") << image.nu << ' ' << image.nv << '\n'
     << (first_byte == 1 ? "-1.0" : "1.0") << '\n';
  os.write(reinterpret_cast<const char*>(image.values.data()),
           static_cast<std::streamsize>(image.values.size() * sizeof(float)));
  return os.good();
}

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes channel `channel` of `image` as an 8-bit RGB PNG of `nu x nv` pixels
/// shown with `v` upward, the values from `low` to `high` through a dark-blue, green,
/// yellow colour map (values outside are clamped).
inline bool write_attribute_image_PNG(std::ostream& os, const Cylindrical_attribute_image& image,
                                      std::size_t channel, double low, double high)
{
  // control points of a viridis-like map
  static const std::array<std::array<double, 3>, 5> map{{{0.267, 0.005, 0.329},
                                                         {0.230, 0.322, 0.546},
                                                         {0.128, 0.567, 0.551},
                                                         {0.369, 0.789, 0.383},
                                                         {0.993, 0.906, 0.144}}};
  const std::size_t n = static_cast<std::size_t>(image.nu) * image.nv;
  std::vector<unsigned char> rgb(3 * n);
  for(std::size_t k = 0; k < n; ++k)
  {
    const double x = high > low ? (image.values[image.channels * k + channel] - low) / (high - low) : 0.5;
    const double t = std::min(1.0, std::max(0.0, std::isfinite(x) ? x : 0.0)) * (map.size() - 1);
    const std::size_t a = std::min<std::size_t>(static_cast<std::size_t>(t), map.size() - 2);
    const double w = t - a;
    for(int c = 0; c < 3; ++c)
      rgb[3 * k + c] = internal::Cylindrical::to_byte((1 - w) * map[a][c] + w * map[a + 1][c]);
  }
  rgb = internal::Cylindrical::rows_top_down(rgb, image.nu, image.nv, 3);
  return internal::Cylindrical::write_rgb8_png(os, image.nu, image.nv, rgb.data());
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATTRIBUTE_IMAGE_FILES_H
