// VTK files of tubes with their point data, through VTK's own readers and writer: reads
// `.vtp` (XML PolyData, any encoding VMTK, SimVascular or ParaView write, appended and
// zlib-compressed included) and legacy `.vtk` PolyData; writes a mapped tube as `.vtp`
// with `u`, `v`, the attributes, the turns and the per-face symmetric stretch. VTK's
// messages go to a capturing output window and an error observer, never to stderr,
// and any of them fails the read. The only header of the package that needs VTK.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_VTK_TUBULAR_MESH_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_VTK_TUBULAR_MESH_H

#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/IO/Vertex_attributes.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_check.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_mesh_from_polygon_soup.h>
#include <CGAL/Surface_mesh_parameterization/internal/Cylindrical/Isolated_call.h>

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <fstream>
#include <mutex>
#include <new>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

#ifndef DOXYGEN_RUNNING
} // namespace IO
namespace internal {
namespace Cylindrical {

/// Collects VTK's error and warning texts instead of printing them.
class VTK_message_collector : public vtkOutputWindow
{
public:
  static VTK_message_collector* New()
  {
    auto* collector = new VTK_message_collector;
    collector->InitializeObjectBase();
    return collector;
  }
  vtkTypeMacro(VTK_message_collector, vtkOutputWindow);
  void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override { add(text); }
  // The legacy reader reports a file cut short only as a warning ("Error reading ascii
  // data. Possible mismatch of datasize with declaration.") and fills the rest with
  // zeros: a warning that says "rror" fails the read too.
  void DisplayWarningText(const char* text) override { add_if_error(text); }
  void DisplayGenericWarningText(const char* text) override { add_if_error(text); }
  void DisplayDebugText(const char*) override {}
  std::string first_error;
  void add(const char* text)
  {
    if(first_error.empty() && text != nullptr)
    {
      // VTK's texts read "ERROR: In file, line N\nclass (0x...): message": keep the message
      std::string t(text);
      // generic warnings read "Generic Warning: In file, line N\nmessage"
      const std::size_t colon = t.find("): "), line_end = t.find('\n');
      first_error = colon != std::string::npos     ? t.substr(colon + 3)
                    : line_end != std::string::npos ? t.substr(line_end + 1)
                                                    : t;
      while(!first_error.empty() && (first_error.back() == '\n' || first_error.back() == ' '))
        first_error.pop_back();
    }
  }

private:
  VTK_message_collector() = default;
  void add_if_error(const char* text)
  {
    if(text != nullptr && std::string(text).find("rror") != std::string::npos)
      add(text);
  }
};

/// An observer that turns an object's `ErrorEvent` into a message of the collector.
class VTK_error_observer : public vtkCommand
{
public:
  static VTK_error_observer* New()
  {
    auto* observer = new VTK_error_observer;
    observer->InitializeObjectBase();
    return observer;
  }
  VTK_message_collector* collector = nullptr;
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    if(collector != nullptr)
      collector->add(static_cast<const char*>(data));
  }
};

/// While alive, every VTK message goes to `collector`, and VTK's logger (which prints
/// each error to stderr besides the output window) is silenced. Both are global: one
/// capture at a time, so parallel reads take turns.
class VTK_message_capture
{
public:
  /// `take_lock` false: the caller holds `mutex()` already (around a `run_isolated`)
  explicit VTK_message_capture(bool take_lock = true)
    : m_lock(mutex(), std::defer_lock), m_previous(vtkOutputWindow::GetInstance()),
      m_verbosity(vtkLogger::GetCurrentVerbosityCutoff()), collector(vtkSmartPointer<VTK_message_collector>::New())
  {
    if(take_lock)
      m_lock.lock();
    vtkOutputWindow::SetInstance(collector);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~VTK_message_capture()
  {
    vtkLogger::SetStderrVerbosity(m_verbosity);
    vtkOutputWindow::SetInstance(m_previous);
  }
  VTK_message_capture(const VTK_message_capture&) = delete;
  VTK_message_capture& operator=(const VTK_message_capture&) = delete;

  /// also observe `object`'s own errors (VTK sends them there when observed)
  void observe(vtkObject* object)
  {
    auto observer = vtkSmartPointer<VTK_error_observer>::New();
    observer->collector = collector;
    object->AddObserver(vtkCommand::ErrorEvent, observer);
  }

  static std::mutex& mutex()
  {
    static std::mutex m;
    return m;
  }

private:
  std::unique_lock<std::mutex> m_lock;
  vtkSmartPointer<vtkOutputWindow> m_previous;
  vtkLogger::Verbosity m_verbosity;

public:
  vtkSmartPointer<VTK_message_collector> collector;
};

/// Checks the block headers of the raw appended data of a `.vtp` before VTK reads it:
/// a corrupt header can make VTK allocate gigabytes and take minutes. Each array's
/// header must fit in the file, its compressed blocks too, and what they expand to must
/// be at most 10000 times their size (zlib expands 1032 times at most, LZMA less than
/// 7000). Returns what is wrong, or an empty string (also for other encodings).
inline std::string check_vtp_appended_blocks(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t appended = text.find("<AppendedData");
  if(appended == std::string::npos)
    return "";
  const std::size_t tag_end = text.find('>', appended);
  if(tag_end == std::string::npos || text.compare(appended, tag_end - appended, "<AppendedData encoding=\"raw\"") != 0)
    return "";
  const std::size_t underscore = text.find('_', tag_end);
  if(underscore == std::string::npos)
    return "the appended data has no '_' marker";
  const std::size_t data = underscore + 1, size = text.size();
  const std::string head = text.substr(0, appended);
  const std::size_t word = head.find("header_type=\"UInt64\"") != std::string::npos ? 8 : 4;
  const bool compressed = head.find("compressor=\"") != std::string::npos;
  auto read_word = [&](std::size_t at, std::uint64_t& value) {
    if(at > size || size - at < word)
      return false;
    value = 0;
    for(std::size_t b = 0; b < word; ++b) // the files are little-endian ("LittleEndian")
      value |= static_cast<std::uint64_t>(static_cast<unsigned char>(text[at + b])) << (8 * b);
    return true;
  };
  for(std::size_t a = head.find("<DataArray"); a != std::string::npos; a = head.find("<DataArray", a + 1))
  {
    const std::size_t end = head.find('>', a);
    const std::string element = head.substr(a, end == std::string::npos ? std::string::npos : end - a);
    const std::size_t o = element.find("offset=\"");
    if(element.find("format=\"appended\"") == std::string::npos || o == std::string::npos)
      continue;
    const std::uint64_t offset = std::strtoull(element.c_str() + o + 8, nullptr, 10);
    const std::string name = element.find("Name=\"") != std::string::npos
                               ? element.substr(element.find("Name=\"") + 6,
                                                element.find('"', element.find("Name=\"") + 6) - element.find("Name=\"") - 6)
                               : std::string("?");
    const std::string corrupt = "corrupt compression header of array '" + name + "'";
    if(offset > size - data)
      return "array '" + name + "' starts past the end of the file (truncated?)";
    const std::size_t at = data + static_cast<std::size_t>(offset);
    std::uint64_t blocks = 0, block_size = 0, last_size = 0;
    if(!compressed)
    {
      if(!read_word(at, blocks) || blocks > size - at - word)
        return "array '" + name + "' holds more bytes than the file (truncated?)";
      continue;
    }
    if(!read_word(at, blocks) || !read_word(at + word, block_size) || !read_word(at + 2 * word, last_size) ||
       blocks > (size - at) / word || last_size > block_size)
      return corrupt;
    std::uint64_t packed = 0;
    for(std::uint64_t b = 0; b < blocks; ++b)
    {
      std::uint64_t n = 0;
      if(!read_word(at + (3 + b) * word, n) || n > size)
        return corrupt;
      packed += n;
    }
    const std::uint64_t unpacked = blocks == 0 ? 0 : (blocks - 1) * block_size + (last_size == 0 ? block_size : last_size);
    if(packed > size || unpacked > 10000 * packed + 65536)
      return corrupt;
  }
  return "";
}

/// What a VTK file holds, in plain arrays: read by VTK in a child process and sent back.
struct VTK_soup
{
  std::vector<double> xyz;              ///< 3 per point
  std::vector<std::uint64_t> triangles; ///< 3 per triangle
  std::vector<IO::Vertex_attribute> attributes;
  int code = OK;                        ///< `OK`, or the failure's error code, defect and message
  int defect = 0;
  std::string message;

  VTK_soup& fail(Error_code c, Tube_defect d, const std::string& why)
  {
    code = c;
    defect = static_cast<int>(d);
    message = why;
    xyz.clear();
    triangles.clear();
    attributes.clear();
    return *this;
  }

  std::string bytes() const
  {
    Byte_writer out;
    out.put(code);
    out.put(defect);
    out.put(message);
    out.put(xyz);
    out.put(triangles);
    out.put(static_cast<std::uint64_t>(attributes.size()));
    for(const IO::Vertex_attribute& a : attributes)
    {
      out.put(a.name);
      out.put(static_cast<std::uint64_t>(a.components));
      out.put(a.values);
    }
    return out.bytes;
  }

  bool read(const std::string& bytes)
  {
    Byte_reader in(bytes);
    std::uint64_t count = 0;
    if(!in.get(code) || !in.get(defect) || !in.get(message) || !in.get(xyz) || !in.get(triangles) || !in.get(count) ||
       count > bytes.size())
      return false;
    attributes.resize(static_cast<std::size_t>(count));
    for(IO::Vertex_attribute& a : attributes)
    {
      std::uint64_t components = 0;
      if(!in.get(a.name) || !in.get(components) || !in.get(a.values))
        return false;
      a.components = static_cast<std::size_t>(components);
    }
    return true;
  }
};

/// The points, triangles and numeric point-data arrays of the `.vtp` or `.vtk` file
/// `path`, through VTK's readers; the caller holds `VTK_message_capture::mutex()`.
inline VTK_soup read_VTK_soup_in_this_process(const std::string& path, const std::string& ext)
{
  VTK_soup soup;
  try
  {
    vtkSmartPointer<vtkPolyData> data;
    {
      VTK_message_capture capture(false);
      vtkSmartPointer<vtkAlgorithm> reader;
      if(ext == "vtp")
      {
        auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
        capture.observe(xml);
        xml->SetFileName(path.c_str());
        xml->Update();
        data = xml->GetOutput();
        reader = xml;
      }
      else
      {
        auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
        capture.observe(legacy);
        legacy->SetFileName(path.c_str());
        if(!legacy->IsFilePolyData())
          capture.collector->add("): the file is not legacy VTK PolyData (another dataset type, or not a VTK file)");
        else
        {
          legacy->Update();
          data = legacy->GetOutput();
        }
        reader = legacy;
      }
      if(!capture.collector->first_error.empty() || reader->GetErrorCode() != 0 || data == nullptr)
        return soup.fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                    "cannot read '" + path + "': " +
                      (capture.collector->first_error.empty() ? std::string("VTK's reader failed")
                                                              : capture.collector->first_error));
    }
    const vtkIdType n = data->GetNumberOfPoints();
    if(n == 0)
      return soup.fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "'" + path + "' has no points");
    vtkCellArray* polys = data->GetPolys();
    const vtkIdType n_polys = polys ? polys->GetNumberOfCells() : 0;
    const vtkIdType n_strips = data->GetStrips() ? data->GetStrips()->GetNumberOfCells() : 0;
    if(n_polys == 0 || n_strips > 0)
      return soup.fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                  "'" + path + "' has " + std::to_string(n_polys) + " polygons, " + std::to_string(n_strips) +
                    " triangle strips, " +
                    std::to_string(data->GetLines() ? data->GetLines()->GetNumberOfCells() : 0) +
                    " lines: the surface must be given as polygons (triangles), without strips");

    soup.xyz.reserve(3 * static_cast<std::size_t>(n));
    for(vtkIdType i = 0; i < n; ++i)
    {
      double p[3];
      data->GetPoint(i, p);
      if(!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
        return soup.fail(ERROR_DEGENERATE_INPUT, Tube_defect::Non_finite_point,
                    "'" + path + "': point " + std::to_string(i) + " has a NaN or infinite coordinate");
      soup.xyz.insert(soup.xyz.end(), p, p + 3);
    }
    soup.triangles.reserve(3 * static_cast<std::size_t>(n_polys));
    auto ids = vtkSmartPointer<vtkIdList>::New();
    for(vtkIdType c = 0; c < n_polys; ++c)
    {
      polys->GetCellAtId(c, ids);
      if(ids->GetNumberOfIds() != 3)
        return soup.fail(ERROR_NON_TRIANGULAR_MESH, Tube_defect::Not_triangle_mesh,
                    "'" + path + "': polygon " + std::to_string(c) + " has " + std::to_string(ids->GetNumberOfIds()) +
                      " vertices; only triangles are read (triangulate the surface first, e.g. with ParaView's "
                      "Triangulate filter or vtkTriangleFilter)");
      for(int k = 0; k < 3; ++k)
      {
        const vtkIdType id = ids->GetId(k);
        if(id < 0 || id >= n)
          return soup.fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                      "'" + path + "': polygon " + std::to_string(c) + " refers to point " + std::to_string(id) +
                        " of " + std::to_string(n));
        soup.triangles.push_back(static_cast<std::uint64_t>(id));
      }
    }

    vtkPointData* point_data = data->GetPointData();
    for(int a = 0; point_data != nullptr && a < point_data->GetNumberOfArrays(); ++a)
    {
      vtkDataArray* array = point_data->GetArray(a);
      if(array == nullptr) // strings and other non-numeric arrays
        continue;
      IO::Vertex_attribute attribute;
      attribute.name = array->GetName() ? array->GetName() : "array_" + std::to_string(a);
      attribute.components = static_cast<std::size_t>(array->GetNumberOfComponents());
      if(array->GetNumberOfTuples() != n || attribute.components == 0)
        return soup.fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                    "'" + path + "': point-data array '" + attribute.name + "' has " +
                      std::to_string(array->GetNumberOfTuples()) + " values, the mesh " + std::to_string(n) +
                      " points");
      attribute.values.resize(attribute.components * static_cast<std::size_t>(n));
      for(vtkIdType i = 0; i < n; ++i)
        for(std::size_t c = 0; c < attribute.components; ++c)
          attribute.values[attribute.components * i + c] = array->GetComponent(i, static_cast<int>(c));
      soup.attributes.push_back(std::move(attribute));
    }
  }
  catch(const std::bad_alloc&)
  {
    return soup.fail(ERROR_OUT_OF_MEMORY, Tube_defect::Empty_mesh, "out of memory while reading '" + path + "'");
  }
  return soup;
}

} // namespace Cylindrical
} // namespace internal
namespace IO {
#endif

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief reads the tube of the VTK PolyData file `path` (`.vtp`: XML, any encoding and
/// compression; `.vtk`: legacy, ASCII or binary) into `tm` and its numeric point-data
/// arrays into `attributes` (in the order of `vertices(tm)`), then checks and repairs it
/// as `read_tubular_mesh()` does.
///
/// Never prints; on failure `tm` and `attributes` are empty and `check` says why:
/// `ERROR_EMPTY_MESH` for a file that cannot be opened or parsed (truncated, a corrupt
/// compressed block, not PolyData: VTK's own message follows), that has no points or no
/// polygons (lines and triangle strips are named), or whose point-data array has not
/// one value per point; `ERROR_NON_TRIANGULAR_MESH` for a polygon that is not a
/// triangle (triangulate it first); `ERROR_DEGENERATE_INPUT` for a non-finite point;
/// or the verdicts of `check_tubular_polygon_soup()` and `check_tubular_mesh()`.
template <class TriangleMesh>
Tubular_mesh_reading read_VTK_tubular_mesh(const std::string& path, TriangleMesh& tm,
                                           std::vector<Vertex_attribute>& attributes, bool repair = true)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
  namespace cyl = Surface_mesh_parameterization::internal::Cylindrical;
  Tubular_mesh_reading result;
  clear(tm);
  attributes.clear();
  auto fail = [&](Error_code code, Tube_defect defect, const std::string& message) {
    result.check = cyl::make_defect(code, defect, message);
    clear(tm);
    attributes.clear();
    return result;
  };
  {
    std::ifstream probe(path, std::ios::binary | std::ios::ate);
    if(!probe)
      return fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "cannot open '" + path + "'");
    if(probe.tellg() <= 0)
      return fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "'" + path + "' is empty");
  }
  const std::string ext = cyl::lower_case_extension(path);
  if(ext != "vtp" && ext != "vtk")
    return fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                "cannot read '" + path + "' as VTK PolyData: the extension must be .vtp or .vtk");

  if(ext == "vtp")
  {
    const std::string problem = cyl::check_vtp_appended_blocks(path);
    if(!problem.empty())
      return fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh, "cannot read '" + path + "': " + problem);
  }
  cyl::VTK_soup soup;
  {
    // VTK's readers trust the file (a malformed legacy file can crash them): they run in
    // a child process, and VTK's global message routing is held for the duration.
    std::lock_guard<std::mutex> vtk_lock(cyl::VTK_message_capture::mutex());
    const cyl::Isolated_result isolated =
      cyl::run_isolated([&path, &ext](bool in_child) {
        // VTK's thread pool (TBB here) may have been started by the parent, whose threads
        // the child does not have: the child reads sequentially
        if(in_child)
          vtkSMPTools::SetBackend("Sequential");
        return cyl::read_VTK_soup_in_this_process(path, ext).bytes();
      });
    if(!isolated.completed)
      return fail(ERROR_EMPTY_MESH, Tube_defect::Empty_mesh,
                  "cannot read '" + path + "': VTK's reader " + isolated.failure + " on it (a malformed file?)");
    if(!soup.read(isolated.bytes))
      return fail(ERROR_OUT_OF_MEMORY, Tube_defect::Empty_mesh, "the result of reading '" + path + "' was lost");
  }
  if(soup.code != OK)
    return fail(static_cast<Error_code>(soup.code), static_cast<Tube_defect>(soup.defect), soup.message);
  attributes = std::move(soup.attributes);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  try
  {
    points.reserve(soup.xyz.size() / 3);
    for(std::size_t i = 0; i + 2 < soup.xyz.size(); i += 3)
      points.push_back(Point(soup.xyz[i], soup.xyz[i + 1], soup.xyz[i + 2]));
    polygons.reserve(soup.triangles.size() / 3);
    for(std::size_t i = 0; i + 2 < soup.triangles.size(); i += 3)
      polygons.push_back({static_cast<std::size_t>(soup.triangles[i]), static_cast<std::size_t>(soup.triangles[i + 1]),
                          static_cast<std::size_t>(soup.triangles[i + 2])});
  }
  catch(const std::bad_alloc&)
  {
    return fail(ERROR_OUT_OF_MEMORY, Tube_defect::Empty_mesh, "out of memory while reading '" + path + "'");
  }
  result.read = true;
  const Tubular_mesh_from_soup built = tubular_mesh_from_polygon_soup(points, polygons, tm, repair);
  result.check = built.check;
  result.repaired_edges = built.repaired_edges;
  if(!result.check.is_valid())
  {
    if(result.check.code == ERROR_OUT_OF_MEMORY) // the file's name tells the user more
      result.check.message = "out of memory while checking '" + path + "'";
    attributes.clear();
    return result;
  }
  cyl::extend_attributes_to_split_vertices(tm, points.size(), attributes);
  return result;
}

/// \ingroup PkgCylindricalParameterizationIO
///
/// \brief writes the map `(uvmap, turns_map)` of `tm` onto the cylinder of height
/// `height` to `os` (opened in binary mode) as VTK XML PolyData (binary, appended,
/// zlib-compressed, as ParaView writes it). Point data: `u`, `v`, `uv` (the two as the active texture
/// coordinates) and every array of `attributes`; cell data: `turns` and `corner_u` (per
/// face corner, in the order `source(halfedge(f))`, `target(halfedge(f))`,
/// `target(next(halfedge(f)))`: the turns of the halfedge leaving the corner and the
/// corner's lifted `u`) and `symmetric_stretch`; field data: `cylinder_height`.
/// \return false, with the reason in `error`, when VTK cannot encode it or `os` fails
template <class TriangleMesh, class VertexUVMap, class HalfedgeTurnsMap>
bool write_cylindrical_VTP(std::ostream& os, const TriangleMesh& tm, VertexUVMap uvmap,
                           HalfedgeTurnsMap turns_map, double height, const std::vector<Vertex_attribute>& attributes,
                           std::string& error)
{
  const auto vpm = get_const_property_map(CGAL::vertex_point, tm);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto index = get(CGAL::dynamic_vertex_property_t<vtkIdType>(), tm);
  auto u = vtkSmartPointer<vtkDoubleArray>::New(), v = vtkSmartPointer<vtkDoubleArray>::New();
  auto uv = vtkSmartPointer<vtkDoubleArray>::New();
  u->SetName("u");
  v->SetName("v");
  uv->SetName("uv");
  uv->SetNumberOfComponents(2);
  vtkIdType next_index = 0;
  for(auto vd : vertices(tm))
  {
    const auto& p = get(vpm, vd);
    points->InsertNextPoint(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    const auto t = get(uvmap, vd);
    u->InsertNextValue(CGAL::to_double(t.x()));
    v->InsertNextValue(CGAL::to_double(t.y()));
    uv->InsertNextTuple2(CGAL::to_double(t.x()), CGAL::to_double(t.y()));
    put(index, vd, next_index++);
  }
  data->SetPoints(points);
  data->GetPointData()->AddArray(u);
  data->GetPointData()->AddArray(v);
  data->GetPointData()->SetTCoords(uv);
  for(const Vertex_attribute& a : attributes)
  {
    if(a.size() != static_cast<std::size_t>(next_index))
    {
      error = "attribute '" + a.name + "' has " + std::to_string(a.size()) + " values, the mesh " +
              std::to_string(next_index) + " vertices";
      return false;
    }
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(a.name.c_str());
    array->SetNumberOfComponents(static_cast<int>(a.components));
    array->SetNumberOfTuples(next_index);
    for(std::size_t k = 0; k < a.values.size(); ++k)
      array->SetValue(static_cast<vtkIdType>(k), a.values[k]);
    data->GetPointData()->AddArray(array);
  }

  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  auto turns = vtkSmartPointer<vtkIntArray>::New();
  auto corner_u = vtkSmartPointer<vtkDoubleArray>::New();
  turns->SetName("turns");
  turns->SetNumberOfComponents(3);
  corner_u->SetName("corner_u");
  corner_u->SetNumberOfComponents(3);
  for(auto fd : faces(tm))
  {
    const auto h0 = halfedge(fd, tm);
    const decltype(h0) hs[3] = {h0, next(h0, tm), next(next(h0, tm), tm)};
    vtkIdType ids[3];
    double lifted[3];
    int k[3];
    for(int c = 0; c < 3; ++c)
    {
      ids[c] = get(index, source(hs[c], tm));
      k[c] = get(turns_map, hs[c]);
      const double us = CGAL::to_double(get(uvmap, source(hs[c], tm)).x());
      lifted[c] = c == 0 ? us
                         : Cylinder_domain_traits::lift(lifted[c - 1], CGAL::to_double(get(uvmap, source(hs[c - 1], tm)).x()),
                                                         us, k[c - 1]);
    }
    triangles->InsertNextCell(3, ids);
    turns->InsertNextTuple3(k[0], k[1], k[2]);
    corner_u->InsertNextTuple3(lifted[0], lifted[1], lifted[2]);
  }
  data->SetPolys(triangles);
  const std::vector<double> stretch = cylindrical_face_symmetric_stretch(tm, uvmap, turns_map, height);
  auto stretch_array = vtkSmartPointer<vtkDoubleArray>::New();
  stretch_array->SetName("symmetric_stretch");
  for(double s : stretch)
    stretch_array->InsertNextValue(s);
  data->GetCellData()->AddArray(turns);
  data->GetCellData()->AddArray(corner_u);
  data->GetCellData()->AddArray(stretch_array);
  auto h = vtkSmartPointer<vtkDoubleArray>::New();
  h->SetName("cylinder_height");
  h->InsertNextValue(height);
  data->GetFieldData()->AddArray(h);

  std::string text;
  {
    Surface_mesh_parameterization::internal::Cylindrical::VTK_message_capture capture;
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    capture.observe(writer);
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->SetCompressorTypeToZLib();
    writer->WriteToOutputStringOn();
    if(!writer->Write() || !capture.collector->first_error.empty())
    {
      error = "VTK cannot encode the map: " + capture.collector->first_error;
      return false;
    }
    text = writer->GetOutputString();
  }
  os.write(text.data(), static_cast<std::streamsize>(text.size()));
  if(!os.good())
  {
    error = "writing the map failed";
    return false;
  }
  return true;
}

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_VTK_TUBULAR_MESH_H
