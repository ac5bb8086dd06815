// CGAL's closed scans made into tubes: two holes punched at the ends of the longest side
// of the bounding box, by removing the faces of the star of the extreme vertex on each
// side (a disk on a closed manifold scan, so its removal leaves one boundary loop).
// The benchmarks read the result back through read_tubular_mesh, which repairs what the
// tube contract needs, as the tool does with a user's file.
#ifndef CYLINDRICAL_BENCHMARK_PUNCHED_SCANS_H
#define CYLINDRICAL_BENCHMARK_PUNCHED_SCANS_H

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

/// Extracts `data/meshes/<name>.off` of CGAL's data set into `folder`; returns its path
/// ("" if it failed).
inline std::string extract_cgal_mesh(const std::string& name, const std::string& folder)
{
  const std::string data = "/usr/share/doc/libcgal-demo/data.tar.gz";
  const std::string member = "data/meshes/" + name + ".off";
  const std::string command = "mkdir -p '" + folder + "' && tar -xzf " + data + " -C '" + folder + "' " + member;
  if(std::system(command.c_str()) != 0)
    return "";
  return folder + "/" + member;
}

/// Punches the two holes into the closed mesh `mesh`; false if it has a boundary already.
template <class Mesh>
bool punch_two_holes(Mesh& mesh)
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  for(auto h : halfedges(mesh))
    if(is_border(h, mesh))
      return false;
  // the longest axis of the bounding box, and its two extreme vertices
  std::array<double, 3> low{{1e300, 1e300, 1e300}}, high{{-1e300, -1e300, -1e300}};
  for(vertex_descriptor v : vertices(mesh))
    for(int k = 0; k < 3; ++k)
    {
      low[k] = std::min(low[k], CGAL::to_double(mesh.point(v)[k]));
      high[k] = std::max(high[k], CGAL::to_double(mesh.point(v)[k]));
    }
  int axis = 0;
  for(int k = 1; k < 3; ++k)
    if(high[k] - low[k] > high[axis] - low[axis])
      axis = k;
  vertex_descriptor lowest = *vertices(mesh).begin(), highest = lowest;
  for(vertex_descriptor v : vertices(mesh))
  {
    if(mesh.point(v)[axis] < mesh.point(lowest)[axis]) lowest = v;
    if(mesh.point(v)[axis] > mesh.point(highest)[axis]) highest = v;
  }
  for(vertex_descriptor v : {lowest, highest})
  {
    std::vector<face_descriptor> star;
    for(face_descriptor f : faces_around_target(halfedge(v, mesh), mesh))
      if(f != boost::graph_traits<Mesh>::null_face())
        star.push_back(f);
    for(face_descriptor f : star)
      CGAL::Euler::remove_face(halfedge(f, mesh), mesh);
  }
  mesh.collect_garbage();
  return true;
}

/// CGAL's closed scan `name` punched into a tube, written to `folder/<name>_punched.off`;
/// returns that path ("" if it failed).
template <class Mesh>
std::string punched_cgal_scan(const std::string& name, const std::string& folder)
{
  const std::string path = extract_cgal_mesh(name, folder);
  Mesh mesh;
  if(path.empty() || !CGAL::IO::read_OFF(path, mesh) || !punch_two_holes(mesh))
    return "";
  const std::string out = folder + "/" + name + "_punched.off";
  std::ofstream file(out);
  file.precision(17);
  if(!CGAL::IO::write_OFF(file, mesh))
    return "";
  return out;
}

#endif // CYLINDRICAL_BENCHMARK_PUNCHED_SCANS_H
