// Files of a geometry image: the float positions as PFM (lossless; read back by any
// PFM reader), the normal map and a false-colour picture of the positions as PNG
// (libpng). Each is encoded into memory and written to a stream, so it goes through
// IO::Atomic_output_file like every output. OpenEXR is in Geometry_image_EXR.h: it needs
// OpenImageIO, which programs writing only these files should not have to load.
//
// PFM is a three-line text header and the raw little-endian floats, written here; the
// tests read every PFM we write back through OpenImageIO.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_FILES_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_FILES_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>

#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/PNG_encoder.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Cylindrical {

inline unsigned char to_byte(double x)
{
  return static_cast<unsigned char>(std::lround(255 * std::min(1.0, std::max(0.0, x))));
}

/// `rows` (row 0 at v = 0) flipped so the picture shows v upward: image row 0 is v = h.
template <class T>
std::vector<T> rows_top_down(const std::vector<T>& rows, int width, int height, int channels)
{
  std::vector<T> flipped(rows.size());
  const std::size_t row = static_cast<std::size_t>(width) * channels;
  for(int j = 0; j < height; ++j)
    std::copy(rows.begin() + row * j, rows.begin() + row * (j + 1), flipped.begin() + row * (height - 1 - j));
  return flipped;
}

} // namespace Cylindrical
} // namespace internal
#endif // DOXYGEN_RUNNING

namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes the positions of `image` as a colour PFM: width `nu`, height `nv`,
/// float `x, y, z` per sample, little-endian. PFM stores its bottom row first: the first
/// stored row is `v = 0`, the first column `u = 0`, the last column repeats the first.
/// \return `os.good()`; `os` should be opened in binary mode
inline bool write_geometry_image_PFM(std::ostream& os, const Cylindrical_geometry_image& image)
{
  const std::uint32_t probe = 1;
  unsigned char first_byte;
  std::memcpy(&first_byte, &probe, 1);
  const bool little_endian = first_byte == 1;
  os << "PF\n" << image.nu << ' ' << image.nv << '\n' << (little_endian ? "-1.0" : "1.0") << '\n';
  os.write(reinterpret_cast<const char*>(image.positions.data()),
           static_cast<std::streamsize>(image.positions.size() * sizeof(float)));
  return os.good();
}

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes a normal map (from `geometry_image_normals()`) as an 8-bit RGB PNG of
/// `nu x nv` pixels, colour `(n + 1) / 2`, shown with `v` upward (top row `v = h`).
inline bool write_normal_map_PNG(std::ostream& os, const Cylindrical_geometry_image& image,
                                 const std::vector<float>& normals)
{
  std::vector<unsigned char> rgb(normals.size());
  for(std::size_t k = 0; k < normals.size(); ++k)
    rgb[k] = internal::Cylindrical::to_byte(0.5 * (normals[k] + 1.0));
  rgb = internal::Cylindrical::rows_top_down(rgb, image.nu, image.nv, 3);
  return internal::Cylindrical::write_rgb8_png(os, image.nu, image.nv, rgb.data());
}

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes `image` as a false-colour 8-bit RGB PNG of `nu x nv` pixels: red, green
/// and blue are `x`, `y`, `z` scaled to the image's bounding box, shown with `v` upward.
inline bool write_geometry_image_PNG(std::ostream& os, const Cylindrical_geometry_image& image)
{
  double low[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, high[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(std::size_t k = 0; k < image.positions.size(); ++k)
  {
    low[k % 3] = std::min(low[k % 3], double(image.positions[k]));
    high[k % 3] = std::max(high[k % 3], double(image.positions[k]));
  }
  std::vector<unsigned char> rgb(image.positions.size());
  for(std::size_t k = 0; k < rgb.size(); ++k)
  {
    const double extent = high[k % 3] - low[k % 3];
    rgb[k] = internal::Cylindrical::to_byte(extent > 0 ? (image.positions[k] - low[k % 3]) / extent : 0.5);
  }
  rgb = internal::Cylindrical::rows_top_down(rgb, image.nu, image.nv, 3);
  return internal::Cylindrical::write_rgb8_png(os, image.nu, image.nv, rgb.data());
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_FILES_H
