// Files of a geometry image: the float positions as PFM (lossless; read back by any
// PFM reader, OpenImageIO's included) or OpenEXR, the normal map and a false-colour
// picture of the positions as PNG. PNG and EXR are encoded by OpenImageIO into memory
// and written to a stream, so they go through IO::Atomic_output_file like every output.
//
// PFM is written here, not by OpenImageIO: its PNM plugin (2.4, Debian 12) reads PFM
// but writes float images as 8-bit PPM. PFM is a three-line text header and the raw
// little-endian floats; the tests read every PFM we write back through OpenImageIO.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_FILES_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_FILES_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Cylindrical {

/// Encodes `width x height` pixels of `channels` values of type `type` (rows top to
/// bottom) in `format` ("png", "openexr") and writes the bytes to `os`.
inline bool write_encoded_image(std::ostream& os, const char* format, const char* file_name, int width,
                                int height, int channels, OIIO::TypeDesc type, const void* pixels)
{
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(format);
  if(!out || !out->supports("ioproxy"))
    return false;
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  OIIO::ImageSpec spec(width, height, channels, type);
  if(std::strcmp(format, "openexr") == 0)
    spec.attribute("compression", "zip"); // lossless
  out->set_ioproxy(&memory);
  if(!out->open(file_name, spec) || !out->write_image(type, pixels) || !out->close())
    return false;
  os.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return os.good();
}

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
/// \brief writes the positions of `image` as an OpenEXR file of 32-bit float RGB
/// (zip, lossless), `nu x nv` pixels, shown with `v` upward: the top scanline is `v = h`.
inline bool write_geometry_image_EXR(std::ostream& os, const Cylindrical_geometry_image& image)
{
  const std::vector<float> pixels = internal::Cylindrical::rows_top_down(image.positions, image.nu, image.nv, 3);
  return internal::Cylindrical::write_encoded_image(os, "openexr", "geometry_image.exr", image.nu, image.nv, 3,
                                       OIIO::TypeDesc::FLOAT, pixels.data());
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
  return internal::Cylindrical::write_encoded_image(os, "png", "normals.png", image.nu, image.nv, 3, OIIO::TypeDesc::UINT8,
                                       rgb.data());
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
  return internal::Cylindrical::write_encoded_image(os, "png", "positions.png", image.nu, image.nv, 3, OIIO::TypeDesc::UINT8,
                                       rgb.data());
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_FILES_H
