// The command-line tool: reads a tube, maps it onto the cylinder, writes the map as OBJ
// (and optionally the measures as JSON). Every output appears whole or not at all.
#include "Command_line_options.h"
#include "Sampling_outputs.h"
#include "Solver_threads.h"
#include "Stats_json.h"
#include "Transparent_huge_pages.h"

#include <unistd.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/Atomic_output_file.h>
#include <CGAL/Surface_mesh_parameterization/IO/Cylindrical_OBJ.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>

#include <chrono>
#include <csignal>
#include <iostream>
#include <functional>
#include <memory>
#include <new>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using halfedge_descriptor = boost::graph_traits<Mesh>::halfedge_descriptor;

namespace {

double seconds_since(std::chrono::steady_clock::time_point& start)
{
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - start).count();
  start = now;
  return s;
}

// A progress bar on standard error, shown once a run has taken more than a second.
class Progress_bar
{
public:
  explicit Progress_bar(bool enabled) : m_enabled(enabled), m_start(std::chrono::steady_clock::now()) {}
  ~Progress_bar()
  {
    if(m_shown)
      std::cerr << "\n";
  }
  bool operator()(double fraction)
  {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    if(!m_enabled || elapsed < 1.0)
      return true;
    const int width = 40, filled = static_cast<int>(fraction * width + 0.5);
    const int percent = static_cast<int>(100 * fraction + 0.5);
    if(percent == m_last_percent)
      return true;
    m_last_percent = percent;
    m_shown = true;
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, ' ') << "] " << percent
              << "% " << static_cast<int>(elapsed) << " s" << std::flush;
    return true;
  }

private:
  bool m_enabled, m_shown = false;
  int m_last_percent = -1;
  std::chrono::steady_clock::time_point m_start;
};

int fail(const std::string& message)
{
  std::cerr << "cylindrical_parameterization: " << message << "\n";
  return 1;
}

} // namespace

int run(int argc, char** argv)
{
  Command_line_options options;
  const std::string problem = parse_command_line(argc, argv, options);
  if(options.help)
  {
    std::cout << usage();
    return 0;
  }
  if(!problem.empty())
  {
    std::cerr << "cylindrical_parameterization: " << problem << " (--help lists the options)\n";
    return 2;
  }

  auto start = std::chrono::steady_clock::now();
  Run_summary summary;
  summary.solver_threads = set_solver_threads(options.threads > 0 ? options.threads : idle_cores());
  summary.input = options.input;
  summary.method = options.method;
  summary.solver = SMP::internal::Cylindrical::Sparse_cholesky::name();
  summary.automatic_height = options.automatic_height;

  Mesh mesh;
  const SMP::IO::Tubular_mesh_reading reading = SMP::IO::read_tubular_mesh(options.input, mesh);
  summary.seconds.emplace_back("read_and_check", seconds_since(start));
  if(!reading.check.is_valid())
    return fail(std::string(SMP::cylindrical_error_message(reading.check.code)) + ": " + reading.check.message);
  summary.repaired_edges = reading.repaired_edges;
  if(reading.repaired_edges > 0 && !options.quiet)
    std::cerr << "repaired: split " << reading.repaired_edges
              << " interior edges that joined two vertices of one boundary\n";

  // Open every output before computing, so an unwritable path fails early and cleanly.
  SMP::IO::Atomic_output_file obj(options.output);
  if(!obj.is_open())
    return fail("cannot write '" + options.output + "'");
  const std::string sampling_problem = prepare_sampling_outputs(options);
  if(!sampling_problem.empty())
    return fail(sampling_problem);
  std::unique_ptr<SMP::IO::Atomic_output_file> json;
  if(!options.stats_json.empty())
  {
    json.reset(new SMP::IO::Atomic_output_file(options.stats_json));
    if(!json->is_open())
      return fail("cannot write '" + options.stats_json + "'");
  }

  auto uvmap = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  auto turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  const halfedge_descriptor bhd = SMP::first_boundary_halfedge(mesh); // deterministic: generated tubes start at v = 0
  const auto weights = options.weights == "cotangent" ? SMP::Cylindrical_weights::Cotangent
                                                      : SMP::Cylindrical_weights::Mean_value;
  SMP::Cylindrical_parameterization_report report;
  SMP::Error_code code = SMP::OK;
  if(options.method == "harmonic")
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, decltype(turns)> parameterizer(
      turns, SMP::parameters::cylinder_height(options.height)
               .automatic_cylinder_height(options.automatic_height)
               .cylindrical_weights(weights));
    code = parameterizer.parameterize(mesh, bhd, uvmap);
    report = parameterizer.report();
  }
  else
  {
    Progress_bar bar(!options.quiet);
    SMP::Cylindrical_parameterizer_3<Mesh, decltype(turns)> parameterizer(
      turns, SMP::parameters::cylinder_height(options.height)
               .automatic_cylinder_height(options.automatic_height)
               .refresh_factor(options.refresh_factor)
               .progress_callback(std::function<bool(double)>(std::ref(bar))));
    code = parameterizer.parameterize(mesh, bhd, uvmap);
    report = parameterizer.report();
  }
  for(const auto& phase : report.phase_seconds)
    summary.seconds.emplace_back(phase.first, phase.second);
  seconds_since(start);
  if(code != SMP::OK)
    return fail(std::string(SMP::cylindrical_error_message(code)) + ": " + report.message);

  summary.height = report.height;
  summary.vertices = num_vertices(mesh);
  summary.faces = num_faces(mesh);
  summary.distortion = report.distortion;

  if(!SMP::IO::write_cylindrical_OBJ(obj.stream(), mesh, uvmap, turns))
    return fail("writing '" + options.output + "' failed");
  summary.seconds.emplace_back("write", seconds_since(start));
  const std::string sampling_failure = write_sampling_outputs(options, mesh, uvmap, turns, report.height);
  if(!sampling_failure.empty())
    return fail(sampling_failure);
  if(!options.geometry_image.empty() || !options.remesh.empty() || options.texture)
    summary.seconds.emplace_back("sampling_outputs", seconds_since(start));
  double total = 0;
  for(const auto& s : summary.seconds)
    total += s.second;
  summary.seconds.emplace_back("total", total);
  if(json)
    write_stats_json(json->stream(), summary);
  if(!obj.commit() || (json && !json->commit()))
    return fail("writing the output failed");

  if(!options.quiet)
    std::cerr << "mapped " << summary.faces << " faces onto the cylinder of height " << summary.height
              << " (" << options.method << "): symmetric stretch " << summary.distortion.symmetric_stretch
              << ", L2 stretch " << summary.distortion.l2_stretch << ", " << summary.distortion.flipped_faces
              << " flipped faces, " << total << " s\nwrote " << options.output << "\n";
  return 0;
}

// Interrupted (Ctrl-C, kill): remove the outputs not yet committed and exit with 128 +
// the signal's number, as a shell reports a signal.
extern "C" void on_interrupt(int signal_number)
{
  SMP::IO::remove_uncommitted_output_files();
  _exit(128 + signal_number);
}

// Out of memory anywhere (reading, mapping, measuring, writing) is a clean failure: the
// outputs, not yet committed, are removed as the stack unwinds.
int main(int argc, char** argv)
{
  restart_with_transparent_huge_pages(argv);
  for(int signal_number : {SIGINT, SIGTERM, SIGHUP})
    std::signal(signal_number, on_interrupt);
  try
  {
    return run(argc, argv);
  }
  catch(const std::bad_alloc&)
  {
    return fail("out of memory");
  }
}
