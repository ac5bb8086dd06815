// The manual's worked example of a map that carries data: a bent vessel with a per-vertex
// array "wss" (a made-up wall shear stress: high on the inner wall of the bend, with a
// hot spot), written as a .vtp the way VMTK writes one (binary, appended, zlib), then
// unrolled as the tool does it (progressive map at the automatic height, --start-boundary
// 3,0,0, --angle-origin 4,0,0) and its array sampled on a 512 x 128 grid into a PNG.
//   vessel_pictures OUTPUT_FOLDER      (writes vessel.vtp and vessel_wss.png)
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_attribute_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_orientation.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/Attribute_image_files.h>
#include <CGAL/Surface_mesh_parameterization/IO/VTK_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Point_3 = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point_3>;

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::cerr << "usage: vessel_pictures OUTPUT_FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];

  // the vessel: a 150-degree bend of radius 3 and lumen radius 1, 40 x 120 quads
  Mesh vessel;
  SMP::make_bent_tube(vessel, 3.0, 1.0, 150, 40, 120);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto wss = vtkSmartPointer<vtkDoubleArray>::New();
  wss->SetName("wss");
  for(auto v : vertices(vessel))
  {
    const Point_3& p = vessel.point(v);
    points->InsertNextPoint(p.x(), p.y(), p.z());
    // inner wall (near the bend's axis) high, outer low, and a spot on the outer wall
    const double inner = 3.0 - std::sqrt(p.x() * p.x() + p.y() * p.y()); // -1 outer .. 1 inner
    const Point_3 spot(3.9 * std::cos(1.2), 3.9 * std::sin(1.2), 0.3);
    const double s = CGAL::squared_distance(p, spot);
    wss->InsertNextValue(1.0 + 0.8 * inner + 1.5 * std::exp(-s / 0.08));
  }
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  for(auto f : faces(vessel))
  {
    vtkIdType ids[3];
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, vessel), vessel))
      ids[k++] = static_cast<vtkIdType>(v.idx());
    triangles->InsertNextCell(3, ids);
  }
  data->SetPoints(points);
  data->SetPolys(triangles);
  data->GetPointData()->AddArray(wss);
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetInputData(data);
  writer->SetFileName((folder + "/vessel.vtp").c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  if(writer->Write() != 1)
  {
    std::cerr << "cannot write " << folder << "/vessel.vtp\n";
    return 1;
  }

  // read it back as the tool does, and map it with the tool's orientation options
  Mesh mesh;
  std::vector<SMP::IO::Vertex_attribute> attributes;
  const auto reading = SMP::IO::read_VTK_tubular_mesh(folder + "/vessel.vtp", mesh, attributes);
  if(!reading.check.is_valid())
  {
    std::cerr << reading.check.message << "\n";
    return 1;
  }
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  auto turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  const auto bhd = SMP::nearest_border_halfedge(mesh, Point_3(3, 0, 0));
  SMP::Cylindrical_parameterizer_3<Mesh, decltype(turns)> parameterizer(
    turns, SMP::parameters::automatic_cylinder_height(true));
  if(parameterizer.parameterize(mesh, bhd, uv) != SMP::OK)
  {
    std::cerr << parameterizer.report().message << "\n";
    return 1;
  }
  const double height = parameterizer.report().height;
  SMP::rotate_cylindrical_map(mesh, uv, turns, SMP::nearest_boundary_vertex(mesh, bhd, Point_3(4, 0, 0)));

  const SMP::Cylindrical_point_location<Mesh> locator(mesh, uv, turns, height);
  const auto image = SMP::make_cylindrical_attribute_image(
    mesh, locator, SMP::IO::make_vertex_attribute_map(mesh, *SMP::IO::find_vertex_attribute(attributes, "wss")), 512,
    128);
  const auto range = std::minmax_element(image.values.begin(), image.values.end());
  std::ofstream png(folder + "/vessel_wss.png", std::ios::binary);
  if(!SMP::IO::write_attribute_image_PNG(png, image, 0, *range.first, *range.second))
  {
    std::cerr << "cannot write " << folder << "/vessel_wss.png\n";
    return 1;
  }
  std::cout << "vessel: " << num_faces(mesh) << " faces, height " << height << ", symmetric stretch "
            << parameterizer.report().distortion.symmetric_stretch << ", wss from " << *range.first << " to "
            << *range.second << "\n";
  return 0;
}
