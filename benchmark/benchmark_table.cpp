// The paper's Table 1, measured against the baseline it argues against: for generated
// analogs of the paper's six surfaces (at its face counts and heights) and any mesh files
// given, one row per mesh and method with faces, h, seconds, flipped faces, symmetric /
// L2 / L-infinity stretch, area distortion and the checker's verdict. A method that fails
// gets a row that says why. Printed as a table, and written as CSV and Markdown.
//   cylindrical_benchmark_table [MESH...] [--no-generated] [--csv FILE] [--markdown FILE]
//                               [--height H|auto] [--scale F] [--no-arap]
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cut_and_glue_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_distortion.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterization_checker.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using halfedge_descriptor = boost::graph_traits<Mesh>::halfedge_descriptor;

namespace {

struct Row
{
  std::string mesh, method;
  std::size_t faces = 0;
  double height = 0, seconds = 0;
  bool produced = false; // a map exists (measured even when it is not valid)
  bool valid = false;    // the public checker accepts it
  SMP::Cylindrical_distortion d;
  std::string status = "ok";
};

struct Input
{
  std::string name;
  Mesh mesh;
  double height = 0;     // 0: automatic
  halfedge_descriptor first;
};

// The generated analogs of the paper's Table 1 surfaces, at its face counts and heights.
struct Paper_surface
{
  const char* name;
  SMP::Tube_shape shape;
  int faces;
  double height;
};
const Paper_surface paper_surfaces[] = {
  {"knot", SMP::Tube_shape::Knot, 12768, 7.0},          {"pipe", SMP::Tube_shape::Star_pipe, 23248, 3.0},
  {"head", SMP::Tube_shape::Head, 11538, 1.0},          {"bow", SMP::Tube_shape::Bow, 33702, 2.0},
  {"spring", SMP::Tube_shape::Spring, 19152, 10.0},     {"screwdriver", SMP::Tube_shape::Screwdriver, 53782, 3.0}};

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A package parameterizer run through its `parameterize()`, measured.
template <class Parameterizer>
Row run_parameterizer(Input& in, const std::string& method, Parameterizer parameterizer, UV_map uv, Turns_map turns)
{
  Row row;
  row.mesh = in.name;
  row.method = method;
  row.faces = num_faces(in.mesh);
  const auto start = std::chrono::steady_clock::now();
  const SMP::Error_code code = parameterizer.parameterize(in.mesh, in.first, uv);
  row.seconds = seconds_since(start);
  row.height = parameterizer.report().height;
  if(code != SMP::OK)
  {
    row.status = std::string("FAILED: ") + SMP::cylindrical_error_message(code) + ": " + parameterizer.report().message;
    return row;
  }
  row.produced = true;
  row.d = SMP::measure_cylindrical_distortion(in.mesh, uv, turns, row.height);
  const auto check = SMP::check_cylindrical_parameterization(in.mesh, in.first, uv, turns, row.height);
  row.valid = check.valid;
  if(!check.valid)
    row.status = "INVALID: " + check.message;
  return row;
}

Row stage_row(const Input& in, const std::string& method, const SMP::Cut_and_glue_stages& s,
              const SMP::Cut_and_glue_stage& stage, double seconds)
{
  Row row;
  row.mesh = in.name;
  row.method = method;
  row.faces = num_faces(in.mesh);
  row.height = s.height;
  row.seconds = seconds;
  if(!stage.produced_map())
  {
    row.status = std::string("FAILED: ") + SMP::cylindrical_error_message(stage.code) + ": " + stage.message;
    return row;
  }
  row.produced = true;
  row.d = stage.distortion;
  row.valid = stage.check.valid;
  row.status = std::string(stage.check.valid ? "ok" : "INVALID") + " (" + stage.message + ")";
  return row;
}

std::vector<Row> run_all(Input& in, bool arap)
{
  std::vector<Row> rows;
  Mesh& mesh = in.mesh;
  UV_map uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:bench_uv").first;
  Turns_map turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:bench_turns").first;
  const bool automatic = !(in.height > 0);
  auto report = [&rows](const Row& r) {
    std::fprintf(stderr, "  %-26s %8.2f s  %s\n", r.method.c_str(), r.seconds, r.status.c_str());
    rows.push_back(r);
  };

  using Progressive = SMP::Cylindrical_parameterizer_3<Mesh, Turns_map>;
  using Linear = SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map>;
  if(automatic)
  {
    const Row r = run_parameterizer(in, "progressive", Progressive(turns, SMP::parameters::automatic_cylinder_height(true)), uv, turns);
    in.height = r.height; // the fixed-height methods use the automatic height of a file
    report(r);
  }
  else
    report(run_parameterizer(in, "progressive", Progressive(turns, SMP::parameters::cylinder_height(in.height)), uv, turns));
  report(run_parameterizer(in, "progressive_auto_height", Progressive(turns, SMP::parameters::automatic_cylinder_height(true)), uv, turns));
  report(run_parameterizer(in, "linear", Linear(turns, SMP::parameters::cylinder_height(in.height)), uv, turns));

  std::vector<std::pair<SMP::Cut_and_glue_planar_method, std::string>> methods = {
    {SMP::Cut_and_glue_planar_method::Mean_value_coordinates, "cut_and_glue"}};
  if(arap)
    methods.push_back({SMP::Cut_and_glue_planar_method::ARAP, "cut_and_glue_arap"});
  for(const auto& m : methods)
  {
    const SMP::Cut_and_glue_stages s =
      SMP::cut_and_glue_cylindrical_stages(mesh, in.first, m.first, SMP::parameters::cylinder_height(in.height));
    report(stage_row(in, m.second + "_planar", s, s.planar, s.seconds_cut + s.planar.seconds));
    report(stage_row(in, m.second, s, s.optimized, s.total_seconds()));
  }
  mesh.remove_property_map(uv);
  mesh.remove_property_map(turns);
  return rows;
}

std::string number(double x, int precision = 4)
{
  if(std::isnan(x))
    return "nan";
  if(std::isinf(x))
    return "inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", precision, x);
  return buffer;
}

struct Columns
{
  std::string seconds, flipped, sym, l2, linf, area;
};

Columns columns(const Row& r)
{
  Columns c;
  c.seconds = number(r.seconds, 3);
  if(!r.produced)
    return c;
  c.flipped = std::to_string(r.d.flipped_faces);
  c.sym = number(r.d.symmetric_stretch);
  c.l2 = number(r.d.l2_stretch);
  c.linf = number(r.d.linf_stretch);
  c.area = number(r.d.area_distortion, 2);
  return c;
}

std::string csv_field(const std::string& s)
{
  if(s.find_first_of(",\"\n") == std::string::npos)
    return s;
  std::string q = "\"";
  for(char ch : s)
    q += (ch == '"') ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

void write_csv(std::ostream& os, const std::vector<Row>& rows)
{
  os << "mesh,method,faces,h,seconds,flipped,symmetric_stretch,l2_stretch,linf_stretch,area_distortion,valid,status\n";
  for(const Row& r : rows)
  {
    const Columns c = columns(r);
    os << csv_field(r.mesh) << ',' << r.method << ',' << r.faces << ',' << number(r.height, 4) << ',' << c.seconds << ','
       << c.flipped << ',' << c.sym << ',' << c.l2 << ',' << c.linf << ',' << c.area << ','
       << (r.valid ? "yes" : "no") << ',' << csv_field(r.status) << '\n';
  }
}

void write_markdown(std::ostream& os, const std::vector<Row>& rows)
{
  os << "| mesh | method | faces | h | seconds | flipped | symmetric | L2 | L∞ | area | valid | status |\n"
     << "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|---|\n";
  for(const Row& r : rows)
  {
    const Columns c = columns(r);
    std::string status = r.status;
    for(std::size_t at = status.find('|'); at != std::string::npos; at = status.find('|', at + 2))
      status.replace(at, 1, "\\|");
    const std::string mark = r.valid ? "" : "**";
    const std::string flipped = (c.flipped.empty() || c.flipped == "0") ? c.flipped : "**" + c.flipped + "**";
    os << "| " << r.mesh << " | " << r.method << " | " << r.faces << " | " << number(r.height, 3) << " | "
       << c.seconds << " | " << flipped << " | " << c.sym << " | " << c.l2 << " | " << c.linf
       << " | " << c.area << " | " << (r.valid ? "yes" : "**no**") << " | " << mark << status << mark << " |\n";
  }
}

void print_table(const std::vector<Row>& rows)
{
  std::printf("%-12s %-26s %7s %6s %8s %7s %9s %8s %8s %8s %5s  %s\n", "mesh", "method", "faces", "h",
              "seconds", "flipped", "symmetric", "L2", "Linf", "area", "valid", "status");
  for(const Row& r : rows)
  {
    const Columns c = columns(r);
    std::printf("%-12s %-26s %7zu %6s %8s %7s %9s %8s %8s %8s %5s  %s\n", r.mesh.c_str(), r.method.c_str(),
                r.faces, number(r.height, 3).c_str(), c.seconds.c_str(), c.flipped.c_str(), c.sym.c_str(),
                c.l2.c_str(), c.linf.c_str(), c.area.c_str(), r.valid ? "yes" : "NO", r.status.c_str());
  }
}

int usage()
{
  std::cerr << "usage: cylindrical_benchmark_table [MESH...] [--no-generated] [--csv FILE] [--markdown FILE]\n"
               "                                   [--height H|auto] [--scale F] [--no-arap]\n"
               "  MESH          a tube file (OFF, OBJ, PLY, STL); its height is --height (default auto)\n"
               "  --no-generated  skip the generated analogs of the paper's six surfaces\n"
               "  --scale F     generate the analogs with F times the paper's face counts (default 1)\n"
               "  --no-arap     skip the cut-and-glue rows with ARAP as the planar stage\n";
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::string> files;
  bool generated = true, arap = true;
  std::string csv_path, markdown_path, file_height = "auto";
  double scale = 1.0;
  for(int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc)
      {
        std::cerr << "cylindrical_benchmark_table: " << a << " needs a value\n";
        std::exit(usage());
      }
      return argv[++i];
    };
    if(a == "--no-generated") generated = false;
    else if(a == "--no-arap") arap = false;
    else if(a == "--csv") csv_path = value();
    else if(a == "--markdown") markdown_path = value();
    else if(a == "--height") file_height = value();
    else if(a == "--scale") scale = std::atof(value().c_str());
    else if(a == "--help" || a == "-h") return usage(), 0;
    else if(!a.empty() && a[0] == '-') return std::cerr << "cylindrical_benchmark_table: unknown option " << a << "\n", usage();
    else files.push_back(a);
  }
  if(!(scale > 0))
    return std::cerr << "cylindrical_benchmark_table: --scale must be positive\n", usage();

  std::vector<Row> rows;
  auto run_input = [&](Input& in) {
    std::fprintf(stderr, "%s: %zu faces\n", in.name.c_str(), num_faces(in.mesh));
    const std::vector<Row> r = run_all(in, arap);
    rows.insert(rows.end(), r.begin(), r.end());
  };
  if(generated)
    for(const Paper_surface& s : paper_surfaces)
    {
      Input in;
      in.name = s.name;
      SMP::make_tube(s.shape, static_cast<int>(std::lround(scale * s.faces)), in.mesh);
      in.height = s.height;
      in.first = SMP::first_boundary_halfedge(in.mesh);
      run_input(in);
    }
  for(const std::string& path : files)
  {
    Input in;
    in.name = path.substr(path.find_last_of('/') + 1);
    const SMP::IO::Tubular_mesh_reading reading = SMP::IO::read_tubular_mesh(path, in.mesh);
    if(!reading.check.is_valid())
    {
      Row row;
      row.mesh = in.name;
      row.method = "(input)";
      row.status = std::string("FAILED: ") + SMP::cylindrical_error_message(reading.check.code) + ": " + reading.check.message;
      std::fprintf(stderr, "%s: %s\n", in.name.c_str(), row.status.c_str());
      rows.push_back(row);
      continue;
    }
    in.height = (file_height == "auto") ? 0.0 : std::atof(file_height.c_str());
    in.first = SMP::first_boundary_halfedge(in.mesh);
    run_input(in);
  }

  print_table(rows);
  if(!csv_path.empty())
  {
    std::ofstream out(csv_path);
    write_csv(out, rows);
    if(!out)
      return std::cerr << "cylindrical_benchmark_table: cannot write " << csv_path << "\n", 1;
  }
  if(!markdown_path.empty())
  {
    std::ofstream out(markdown_path);
    write_markdown(out, rows);
    if(!out)
      return std::cerr << "cylindrical_benchmark_table: cannot write " << markdown_path << "\n", 1;
  }
  return 0;
}
