// The fuzz target of the whole path a user's file takes: bytes -> file -> reader and
// input checks -> both parameterizers -> the public checker and the independent oracle.
// Any crash, sanitizer report, hang, or broken promise aborts, so libFuzzer (or the
// replay driver, fuzz_replay_main.cpp) reports it: a rejected file that leaves a mesh
// behind, a valid tube that the linear map with its default weights does not map, a
// successful map that the checker or the oracle refuses, a failed run that wrote the maps.
#include "../Cylindrical_parameterization/independent_map_oracle.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#ifdef CGAL_CYLINDRICAL_HAVE_VTK
#include <CGAL/Surface_mesh_parameterization/IO/VTK_tubular_mesh.h>
#endif

#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;

namespace {

/// Tubes above this size are read and checked but not parameterized: each input must
/// stay fast for the fuzzer to explore.
constexpr std::size_t max_faces_to_parameterize = 2000;

[[noreturn]] void finding(const std::string& what)
{
  std::fprintf(stderr, "fuzz_tube_file: FINDING: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

/// The reader picks the format from the extension; the fuzzer's bytes pick it from
/// their first bytes, so the seeds are plain files of each format.
const char* extension_for(const std::uint8_t* data, std::size_t size)
{
  auto starts_with = [&](const char* word) {
    const std::size_t n = std::strlen(word);
    return size >= n && std::memcmp(data, word, n) == 0;
  };
  if(starts_with("ply"))
    return "ply";
  if(starts_with("solid"))
    return "stl";
  if(starts_with("GOCAD"))
    return "ts";
  if(starts_with("<?xml") || starts_with("<VTKFile"))
    return "vtp";
  if(starts_with("# vtk"))
    return "vtk";
  // OFF, COFF, NOFF, STOFF, 4OFF, nOFF...: the first word ends with "OFF"
  std::size_t word = 0;
  while(word < size && word < 8 && !std::isspace(data[word]))
    ++word;
  if(word >= 3 && std::memcmp(data + word - 3, "OFF", 3) == 0)
    return "off";
  if(size > 0 && std::strchr("v#ogfsmu", static_cast<char>(data[0])) != nullptr && data[0] != 0)
    return "obj";
  if(size >= 84)
    return "stl"; // a binary STL has no magic word
  return "off";
}

std::string scratch_path(const char* extension)
{
  const char* folder = std::getenv("TMPDIR");
  return std::string(folder && *folder ? folder : "/tmp") + "/fuzz_tube_file_" + std::to_string(::getpid()) + "." +
         extension;
}

/// The border halfedge whose target has the lowest index, as the command-line tool chooses.
Mesh::Halfedge_index first_border(const Mesh& mesh)
{
  Mesh::Halfedge_index best;
  for(Mesh::Halfedge_index h : halfedges(mesh))
    if(is_border(h, mesh) && (best == Mesh::null_halfedge() || target(h, mesh) < target(best, mesh)))
      best = h;
  return best;
}

/// FUZZ_TUBE_FILE_VERBOSE=1 prints each input's verdict and each method's outcome.
bool verbose()
{
  static const bool on = std::getenv("FUZZ_TUBE_FILE_VERBOSE") != nullptr;
  return on;
}

/// FUZZ_TUBE_FILE_SAVE_FAILURES=FOLDER saves each valid tube a method failed on (not a
/// finding: a method may refuse a hostile tube, e.g. cotangent weights that fold), to
/// study why.
const std::uint8_t* current_data = nullptr;
std::size_t current_size = 0;

void save_failure(const char* method)
{
  const char* folder = std::getenv("FUZZ_TUBE_FILE_SAVE_FAILURES");
  if(!folder)
    return;
  std::uint64_t hash = 1469598103934665603ull;
  for(std::size_t i = 0; i < current_size; ++i)
    hash = (hash ^ current_data[i]) * 1099511628211ull;
  std::string name = std::string(folder) + "/" + method + "-" + std::to_string(hash);
  for(char& c : name)
    if(c == ' ' || c == '(' || c == ')')
      c = '_';
  if(std::FILE* f = std::fopen(name.c_str(), "wb"))
  {
    std::fwrite(current_data, 1, current_size, f);
    std::fclose(f);
  }
}

const Kernel::Point_2 sentinel_uv(-7, -7);
constexpr int sentinel_turns = 77;

/// What a method may answer on a valid tube besides OK.
enum class May_fail
{
  /// never, at a fixed height: the linear map with positive weights is bijective by
  /// Tutte's and Floater's theorems once the input check has refused what they do not
  /// cover (degenerate faces, non-manifold, not a tube); the progressive method places
  /// every vertex in its kernel from a valid base (no failure in 220 s of mutations)
  Never,
  /// only ERROR_CANNOT_SOLVE_LINEAR_SYSTEM: the conformal modulus (automatic height) of a
  /// flattened or sliver-filled tube may not be a positive number
  Automatic_height,
  /// any error: cotangent weights fold on obtuse triangles; a failure must only leave
  /// the maps untouched
  Any_error
};

template <class Parameterizer>
void map_and_check(Mesh& mesh, Parameterizer& parameterizer, UV_map uv, Turns_map turns, const char* method,
                   May_fail may_fail)
{
  for(auto v : vertices(mesh))
    uv[v] = sentinel_uv;
  for(auto h : halfedges(mesh))
    turns[h] = sentinel_turns;
  const Mesh::Halfedge_index border = first_border(mesh);
  const SMP::Error_code code = parameterizer.parameterize(mesh, border, uv);
  const auto& report = parameterizer.report();
  if(verbose())
    std::fprintf(stderr, "  %s: %s\n", method, report.message.c_str());
  if(report.message.empty())
    finding(std::string(method) + ": the report has no message");
  if(code != SMP::OK)
  {
    save_failure(method);
    if(may_fail == May_fail::Never ||
       (may_fail == May_fail::Automatic_height && code != SMP::ERROR_CANNOT_SOLVE_LINEAR_SYSTEM))
      finding(std::string(method) + " failed on a valid tube: " + report.message);
    for(auto v : vertices(mesh))
      if(uv[v] != sentinel_uv)
        finding(std::string(method) + " failed (" + report.message + ") but wrote the uv map");
    for(auto h : halfedges(mesh))
      if(turns[h] != sentinel_turns)
        finding(std::string(method) + " failed (" + report.message + ") but wrote the turns map");
    return;
  }
  const SMP::Cylindrical_map_check check =
    SMP::check_cylindrical_parameterization(mesh, border, uv, turns, report.height);
  if(!check.valid)
    finding(std::string(method) + " returned OK but the checker says: " + check.message);
  // fewer sample points than the tests: each input must stay fast
  const independent_oracle::Sampling sampling{1000, 14, 33, 17};
  const independent_oracle::Oracle_verdict oracle =
    independent_oracle::check_map_independently(mesh, border, uv, turns, report.height, sampling);
  if(!oracle.valid)
    finding(std::string(method) + " returned OK but the independent oracle says: " + oracle.message);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  current_data = data;
  current_size = size;
  const std::string path = scratch_path(extension_for(data, size));
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if(!f)
      finding("cannot write the scratch file " + path);
    if(size > 0 && std::fwrite(data, 1, size, f) != size)
      finding("cannot write the scratch file " + path);
    std::fclose(f);
  }
  Mesh mesh;
  const std::string extension = extension_for(data, size);
  SMP::IO::Tubular_mesh_reading reading;
  if(extension == "vtp" || extension == "vtk")
  {
#ifdef CGAL_CYLINDRICAL_HAVE_VTK
    std::vector<SMP::IO::Vertex_attribute> attributes;
    reading = SMP::IO::read_VTK_tubular_mesh(path, mesh, attributes);
    if(reading.check.is_valid())
      for(const auto& a : attributes)
        if(a.size() != num_vertices(mesh))
          finding("attribute '" + a.name + "' does not have one value per vertex");
#else
    std::remove(path.c_str());
    return 0;
#endif
  }
  else
    reading = SMP::IO::read_tubular_mesh(path, mesh);
  std::remove(path.c_str());

  if(verbose())
    std::fprintf(stderr, "  read: %s (%zu faces)\n", reading.check.message.c_str(), std::size_t(num_faces(mesh)));
  if(reading.check.message.empty())
    finding("the reader's verdict has no message");
  if(!reading.check.is_valid())
  {
    if(num_vertices(mesh) != 0 || num_faces(mesh) != 0)
      finding("a rejected file left a mesh behind: " + reading.check.message);
    return 0;
  }
  const SMP::Tube_check_result again = SMP::check_tubular_mesh(mesh);
  if(!again.is_valid())
    finding("the reader accepted a mesh that check_tubular_mesh rejects: " + again.message);
  if(num_faces(mesh) > max_faces_to_parameterize)
    return 0;

  UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:fuzz_uv").first;
  Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:fuzz_turns").first;
  // The input's last byte varies the options, so both heights and both weights are met.
  const unsigned variant = size > 0 ? data[size - 1] : 0;
  const bool automatic = (variant & 1) != 0;
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> harmonic(turns, SMP::parameters::cylinder_height(2.0));
    map_and_check(mesh, harmonic, uv, turns, "harmonic (mean value)", May_fail::Never);
  }
  if(automatic)
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> harmonic(
      turns, SMP::parameters::automatic_cylinder_height(true));
    map_and_check(mesh, harmonic, uv, turns, "harmonic (mean value, automatic height)", May_fail::Automatic_height);
  }
  if(variant & 2)
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> cotangent(
      turns, SMP::parameters::cylinder_height(2.0).cylindrical_weights(SMP::Cylindrical_weights::Cotangent));
    map_and_check(mesh, cotangent, uv, turns, "harmonic (cotangent)", May_fail::Any_error);
  }
  {
    SMP::Cylindrical_parameterizer_3<Mesh, Turns_map> progressive(
      turns, SMP::parameters::cylinder_height(2.0).automatic_cylinder_height(!automatic));
    map_and_check(mesh, progressive, uv, turns, "progressive", automatic ? May_fail::Never : May_fail::Automatic_height);
  }
  return 0;
}
