// The positions of a geometry image as OpenEXR, encoded by OpenImageIO into memory and
// written to a stream (so it goes through IO::Atomic_output_file like every output).
// A header of its own: OpenImageIO is a large library, needed by no other output.
// Link OpenImageIO (Debian: libopenimageio-dev) to use it.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_EXR_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_EXR_H

#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/IO/Geometry_image_files.h>

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <memory>
#include <ostream>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes the positions of `image` as an OpenEXR file of 32-bit float RGB
/// (zip, lossless), `nu x nv` pixels, shown with `v` upward: the top scanline is `v = h`.
/// Needs OpenImageIO.
/// \return false if OpenImageIO has no OpenEXR writer or the encoding or `os` fails
inline bool write_geometry_image_EXR(std::ostream& os, const Cylindrical_geometry_image& image)
{
  const std::vector<float> pixels = internal::Cylindrical::rows_top_down(image.positions, image.nu, image.nv, 3);
  std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("openexr");
  if(!out || !out->supports("ioproxy"))
    return false;
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  OIIO::ImageSpec spec(image.nu, image.nv, 3, OIIO::TypeDesc::FLOAT);
  spec.attribute("compression", "zip");
  out->set_ioproxy(&memory);
  if(!out->open("geometry_image.exr", spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels.data()) ||
     !out->close())
    return false;
  os.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return os.good();
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_GEOMETRY_IMAGE_EXR_H
