// VTK files for the tests and the fuzz corpus, written by VTK itself: the polydata of a
// tube with point arrays, and one broken file per defect the reader must refuse (no
// polygons, a quad, truncated, a corrupt zlib block, an array short of one value,
// legacy data of another type).
#ifndef CYLINDRICAL_TEST_VTK_TEST_FILES_H
#define CYLINDRICAL_TEST_VTK_TEST_FILES_H

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <CGAL/boost/graph/iterator.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

// The polydata of `mesh` (its triangles as polygons, or as lines), with the point arrays
// "x" (the x coordinate), "position" (the point, 3 components) and "thickness" (float).
template <class Mesh>
vtkSmartPointer<vtkPolyData> polydata_of(const Mesh& mesh, bool with_polygons = true)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto x = vtkSmartPointer<vtkDoubleArray>::New();
  x->SetName("x");
  auto position = vtkSmartPointer<vtkDoubleArray>::New();
  position->SetName("position");
  position->SetNumberOfComponents(3);
  auto thickness = vtkSmartPointer<vtkFloatArray>::New();
  thickness->SetName("thickness");
  for(auto v : vertices(mesh))
  {
    const auto& p = mesh.point(v);
    points->InsertNextPoint(p.x(), p.y(), p.z());
    x->InsertNextValue(p.x());
    position->InsertNextTuple3(p.x(), p.y(), p.z());
    thickness->InsertNextValue(static_cast<float>(0.1 + 0.01 * p.z()));
  }
  data->SetPoints(points);
  data->GetPointData()->AddArray(x);
  data->GetPointData()->AddArray(position);
  data->GetPointData()->AddArray(thickness);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for(auto f : faces(mesh))
  {
    vtkIdType ids[3];
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh))
      ids[k++] = static_cast<vtkIdType>(v.idx());
    cells->InsertNextCell(3, ids);
  }
  if(with_polygons)
    data->SetPolys(cells);
  else
    data->SetLines(cells);
  return data;
}

inline void write_vtp(vtkPolyData* data, const std::string& path, bool ascii = false)
{
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  if(ascii)
    writer->SetDataModeToAscii();
  else
  {
    // as VMTK and ParaView write them
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    writer->EncodeAppendedDataOff();
  }
  if(writer->Write() != 1)
    throw std::runtime_error("VTK cannot write " + path);
}

inline std::string file_text(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void write_text(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

/// Writes the broken files `broken_*.vtp` / `.vtk` of `mesh` (a tube with at least 10
/// vertices) into `folder`.
template <class Mesh>
void write_broken_vtk_files(const Mesh& mesh, const std::string& folder)
{
  write_vtp(polydata_of(mesh, false), folder + "/broken_lines.vtp");
  {
    auto data = polydata_of(mesh);
    auto quads = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType quad[4] = {0, 1, 9, 8};
    quads->InsertNextCell(4, quad);
    data->SetPolys(quads);
    write_vtp(data, folder + "/broken_quad.vtp");
  }
  const std::string good_path = folder + "/valid_for_broken.vtp";
  write_vtp(polydata_of(mesh), good_path);
  const std::string good = file_text(good_path);
  std::remove(good_path.c_str());
  write_text(folder + "/broken_truncated.vtp", good.substr(0, good.size() / 2));
  // bytes of the first compressed block flipped
  std::string corrupt = good;
  const std::size_t data_start = corrupt.find("<AppendedData encoding=\"raw\">");
  if(data_start == std::string::npos)
    throw std::runtime_error("no raw appended data");
  for(std::size_t k = data_start + 60; k < data_start + 400 && k < corrupt.size(); ++k)
    corrupt[k] = static_cast<char>(corrupt[k] ^ 0x5a);
  write_text(folder + "/broken_corrupt_zlib.vtp", corrupt);
  // an ASCII file whose array "x" lost its last value
  const std::string ascii_path = folder + "/ascii_for_broken.vtp";
  write_vtp(polydata_of(mesh), ascii_path, true);
  std::string ascii = file_text(ascii_path);
  std::remove(ascii_path.c_str());
  const std::size_t x = ascii.find("Name=\"x\"");
  const std::size_t end = ascii.find("</DataArray>", x);
  const std::size_t last = ascii.find_last_not_of(" \n", end - 1);
  const std::size_t cut = ascii.find_last_of(" \n", last);
  ascii.erase(cut, last - cut + 1);
  write_text(folder + "/broken_short_array.vtp", ascii);
  write_text(folder + "/broken_unstructured.vtk",
             "# vtk DataFile Version 3.0\nx\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 0 float\n");
}

#endif // CYLINDRICAL_TEST_VTK_TEST_FILES_H
