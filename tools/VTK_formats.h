// The tool's VTK formats (.vtp and .vtk inputs, .vtp outputs) live in a module that is
// loaded only when such a file is read or written: linked into the tool, VTK's libraries
// more than doubled the start-up of every run (--help 100 ms -> 255 ms), VTK files or not.
// The module is built next to the tool when CMake finds VTK.
#ifndef CYLINDRICAL_PARAMETERIZATION_VTK_FORMATS_H
#define CYLINDRICAL_PARAMETERIZATION_VTK_FORMATS_H

#include "Tool_mesh.h"

#include <CGAL/Surface_mesh_parameterization/IO/Vertex_attributes.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>

#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <ostream>
#include <string>
#include <vector>

namespace vtk_formats {

namespace SMP = CGAL::Surface_mesh_parameterization;
using tool_mesh::Mesh;
using tool_mesh::Turns_map;
using tool_mesh::UV_map;

/// The module's entry points, as `IO::read_VTK_tubular_mesh()` and `IO::write_cylindrical_VTP()`.
struct Functions
{
  SMP::IO::Tubular_mesh_reading (*read)(const std::string& path, Mesh& mesh,
                                        std::vector<SMP::IO::Vertex_attribute>& attributes);
  bool (*write)(std::ostream& os, const Mesh& mesh, UV_map uv, Turns_map turns, double height,
                const std::vector<SMP::IO::Vertex_attribute>& attributes, std::string& error);
};

/// The name of the module's one exported function, `const Functions* (void)`.
constexpr const char* entry_point = "cylindrical_vtk_formats";
constexpr const char* module_file = "cylindrical_parameterization_vtk.so";

/// The module's functions, loaded on first use from the tool's own folder; nullptr (with
/// the reason in `error`) when this build has no VTK or the module cannot be loaded.
inline const Functions* load(std::string& error)
{
  static std::string failure;
  static const Functions* functions = [] () -> const Functions* {
    char self[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
    std::string folder = n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string();
    folder = folder.substr(0, folder.find_last_of('/') + 1);
    const std::string path = folder + module_file;
    if(::access(path.c_str(), F_OK) != 0)
    {
      failure = "this build of the tool has no VTK (install libvtk9-dev and rebuild)";
      return nullptr;
    }
    void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if(module == nullptr)
    {
      const char* why = ::dlerror();
      failure = "cannot load the tool's VTK module: " + std::string(why ? why : path);
      return nullptr;
    }
    using Entry = const Functions* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(module, entry_point));
    if(entry == nullptr)
    {
      failure = "the tool's VTK module '" + path + "' has no entry point";
      return nullptr;
    }
    return entry();
  }();
  error = failure;
  return functions;
}

} // namespace vtk_formats

#endif // CYLINDRICAL_PARAMETERIZATION_VTK_FORMATS_H
