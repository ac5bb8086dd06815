// The sampling outputs of the command-line tool: the geometry image (PFM, normal map and
// false-colour PNG), its remesh, and the iso-line texture set (PNG, MTL, textured OBJ).
// `prepare_sampling_outputs` checks the options and the output paths before any work;
// `write_sampling_outputs` computes and writes everything through IO::Atomic_output_file,
// committing the files only once all of them are written.
#ifndef CYLINDRICAL_PARAMETERIZATION_SAMPLING_OUTPUTS_H
#define CYLINDRICAL_PARAMETERIZATION_SAMPLING_OUTPUTS_H

#include "Command_line_options.h"

#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_point_location.h>
#include <CGAL/Surface_mesh_parameterization/IO/Atomic_output_file.h>
#include <CGAL/Surface_mesh_parameterization/IO/Geometry_image_files.h>
#include <CGAL/Surface_mesh_parameterization/IO/Iso_line_texture.h>

#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/PLY.h>
#include <CGAL/boost/graph/IO/STL.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

/// What the sampling options ask for, with every file name spelled out.
struct Sampling_plan
{
  int nu = 0, nv = 0; ///< 0: no geometry image
  std::string pfm, normals_png, positions_png;
  std::string remesh;
  std::string textured_obj, mtl, texture_png;

  std::vector<std::string> files() const
  {
    std::vector<std::string> all;
    for(const std::string* f : {&pfm, &normals_png, &positions_png, &remesh, &textured_obj, &mtl, &texture_png})
      if(!f->empty())
        all.push_back(*f);
    return all;
  }
};

namespace sampling_outputs_internal {

inline std::string lower_extension(const std::string& path)
{
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return e;
}

/// Parses "NUxNV" (or "NUXNV"); false if it is not two positive integers.
inline bool parse_resolution(const std::string& s, int& nu, int& nv)
{
  const std::size_t x = s.find_first_of("xX");
  if(x == std::string::npos || x == 0 || x + 1 == s.size())
    return false;
  auto digits = [](const std::string& t) {
    return !t.empty() && t.size() <= 6 && std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  const std::string a = s.substr(0, x), b = s.substr(x + 1);
  if(!digits(a) || !digits(b))
    return false;
  nu = std::stoi(a);
  nv = std::stoi(b);
  return true;
}

} // namespace sampling_outputs_internal

/// Fills `plan` from the options; returns what is wrong, or an empty string.
inline std::string make_sampling_plan(const Command_line_options& o, Sampling_plan& plan)
{
  namespace si = sampling_outputs_internal;
  plan = Sampling_plan();
  if(!o.geometry_image_output.empty() && o.geometry_image.empty())
    return "--geometry-image-output needs --geometry-image NUxNV";
  if(!o.geometry_image.empty() && o.geometry_image_output.empty() && o.remesh.empty())
    return "--geometry-image " + o.geometry_image + " needs --geometry-image-output PREFIX or --remesh FILE";
  if(!o.geometry_image.empty())
  {
    if(!si::parse_resolution(o.geometry_image, plan.nu, plan.nv))
      return "--geometry-image takes NUxNV, two whole numbers like 257x257, not '" + o.geometry_image + "'";
    if(plan.nu < 2 || plan.nv < 2)
      return "--geometry-image " + o.geometry_image + ": each resolution must be at least 2";
    if(plan.nu > 16384 || plan.nv > 16384 || static_cast<double>(plan.nu) * plan.nv > 64.0 * 1024 * 1024)
      return "--geometry-image " + o.geometry_image + " is too large (at most 16384 per side and 2^26 samples)";
  }
  else if(!o.remesh.empty())
    plan.nu = plan.nv = 257; // the paper's resolution
  if(!o.remesh.empty())
  {
    const std::string e = si::lower_extension(o.remesh);
    if(e != ".off" && e != ".obj" && e != ".ply" && e != ".stl")
      return "--remesh writes OFF, OBJ, PLY or STL; '" + o.remesh + "' has none of these extensions";
    if(plan.nu < 4)
      return "--remesh needs at least 4 columns in --geometry-image (3 vertices per ring)";
    plan.remesh = o.remesh;
  }
  if(!o.geometry_image_output.empty())
  {
    plan.pfm = o.geometry_image_output + ".pfm";
    plan.normals_png = o.geometry_image_output + "_normals.png";
    plan.positions_png = o.geometry_image_output + "_positions.png";
  }
  if(o.texture)
  {
    if(o.output.empty())
      return "--texture needs an output file to name its files after";
    std::filesystem::path stem(o.output);
    stem.replace_extension();
    plan.textured_obj = stem.string() + "_textured.obj";
    plan.mtl = stem.string() + ".mtl";
    plan.texture_png = stem.string() + "_isolines.png";
  }
  return "";
}

/// Validates the sampling options and checks that every output path can be written
/// (a temporary file is created beside each and removed). Returns an error message, or
/// an empty string when there is nothing to complain about.
inline std::string prepare_sampling_outputs(const Command_line_options& options)
{
  Sampling_plan plan;
  const std::string problem = make_sampling_plan(options, plan);
  if(!problem.empty())
    return problem;
  for(const std::string& file : plan.files())
  {
    std::error_code ec;
    if(std::filesystem::is_directory(file, ec))
      return "cannot write '" + file + "': it is a directory";
    CGAL::Surface_mesh_parameterization::IO::Atomic_output_file probe(file, std::ios::out | std::ios::binary);
    if(!probe.is_open())
      return "cannot write '" + file + "'";
  }
  return "";
}

/// Writes every sampling output the options ask for, of the map `(uvmap, turns)` of
/// `mesh` onto the cylinder of height `height`. Nothing is left half-written: the files
/// are written to temporaries and renamed into place once all are complete. Returns an
/// error message, or an empty string on success (also when nothing was asked for).
/// \tparam Mesh a `CGAL::Surface_mesh` or another `MutableFaceGraph` with internal points
template <class Mesh, class UVMap, class TurnsMap>
std::string write_sampling_outputs(const Command_line_options& options, const Mesh& mesh, UVMap uvmap,
                                   TurnsMap turns, double height)
{
  namespace SMP = CGAL::Surface_mesh_parameterization;
  using File = SMP::IO::Atomic_output_file;
  Sampling_plan plan;
  const std::string problem = make_sampling_plan(options, plan);
  if(!problem.empty())
    return problem;
  if(plan.files().empty())
    return "";
  if(!(height > 0))
    return "the cylinder height is not positive";

  std::vector<std::unique_ptr<File>> files;
  std::string failed;
  auto open = [&](const std::string& path) -> std::ostream* {
    files.emplace_back(new File(path, std::ios::out | std::ios::binary));
    if(!files.back()->is_open())
    {
      failed = "cannot write '" + path + "'";
      return nullptr;
    }
    return &files.back()->stream();
  };
  auto write = [&](const std::string& path, auto&& writer) {
    if(!failed.empty() || path.empty())
      return;
    std::ostream* os = open(path);
    if(os && !writer(*os))
      failed = "writing '" + path + "' failed";
  };

  if(plan.nu > 0)
  {
    const SMP::Cylindrical_point_location<Mesh> locator(mesh, uvmap, turns, height);
    const SMP::Cylindrical_geometry_image image = SMP::make_cylindrical_geometry_image(locator, plan.nu, plan.nv);
    write(plan.pfm, [&](std::ostream& os) { return SMP::IO::write_geometry_image_PFM(os, image); });
    write(plan.normals_png, [&](std::ostream& os) {
      return SMP::IO::write_normal_map_PNG(os, image, SMP::geometry_image_normals(image));
    });
    write(plan.positions_png, [&](std::ostream& os) { return SMP::IO::write_geometry_image_PNG(os, image); });
    write(plan.remesh, [&](std::ostream& os) {
      Mesh remeshed;
      SMP::geometry_image_to_mesh(image, remeshed);
      const std::string e = sampling_outputs_internal::lower_extension(plan.remesh);
      const auto np = CGAL::parameters::stream_precision(9);
      if(e == ".off")
        return CGAL::IO::write_OFF(os, remeshed, np);
      if(e == ".obj")
        return CGAL::IO::write_OBJ(os, remeshed, np);
      if(e == ".ply")
        return CGAL::IO::write_PLY(os, remeshed, np);
      return CGAL::IO::write_STL(os, remeshed, np);
    });
  }
  if(!plan.textured_obj.empty())
  {
    const std::string mtl_name = std::filesystem::path(plan.mtl).filename().string();
    const std::string png_name = std::filesystem::path(plan.texture_png).filename().string();
    write(plan.texture_png, [&](std::ostream& os) {
      return SMP::IO::write_iso_line_texture_PNG(os, SMP::IO::make_iso_line_texture(height));
    });
    write(plan.mtl, [&](std::ostream& os) { return SMP::IO::write_iso_line_MTL(os, "cylindrical_isolines", png_name); });
    write(plan.textured_obj, [&](std::ostream& os) {
      return SMP::IO::write_textured_cylindrical_OBJ(os, mesh, uvmap, turns, height, mtl_name, "cylindrical_isolines");
    });
  }
  if(!failed.empty())
    return failed; // the destructors remove every temporary
  for(auto& f : files)
    if(!f->commit())
      return "writing '" + f->path() + "' failed";
  return "";
}

#endif // CYLINDRICAL_PARAMETERIZATION_SAMPLING_OUTPUTS_H
