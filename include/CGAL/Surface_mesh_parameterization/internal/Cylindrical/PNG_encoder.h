// 8-bit RGB PNG encoded into memory by libpng's simplified API, then written to a
// stream, so PNG files go through IO::Atomic_output_file like every output. libpng is
// all a PNG needs: a general image library (OpenImageIO) pulls in hundreds of shared
// libraries, whose loading alone took longer than mapping a 50k-face tube.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PNG_ENCODER_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PNG_ENCODER_H

#include <png.h>

#include <cstring>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// Encodes `width x height` RGB pixels, 8 bits per channel, rows top to bottom, as PNG
/// and writes the bytes to `os`. False if libpng refuses (a zero or huge size) or `os` fails.
inline bool write_rgb8_png(std::ostream& os, int width, int height, const unsigned char* rgb)
{
  if(width <= 0 || height <= 0)
    return false;
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  // First call: the encoded size only; second: the bytes.
  png_alloc_size_t size = 0;
  std::vector<unsigned char> bytes;
  bool encoded = png_image_write_to_memory(&image, nullptr, &size, 0, rgb, 0, nullptr) != 0;
  if(encoded)
  {
    bytes.resize(size);
    encoded = png_image_write_to_memory(&image, bytes.data(), &size, 0, rgb, 0, nullptr) != 0;
  }
  png_image_free(&image);
  if(!encoded)
    return false;
  os.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
  return os.good();
}

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_PNG_ENCODER_H
