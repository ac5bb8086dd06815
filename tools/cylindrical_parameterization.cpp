// The command-line tool: reads a tube (with its per-vertex arrays), maps it onto the
// cylinder, writes the map as OBJ, VTP or PLY (and optionally the measures as JSON and
// the sampling outputs). Every output appears whole or not at all. Several inputs (a
// batch) are mapped one process each, so one input's failure or crash stops no other.
#include "Command_line_options.h"
#include "Sampling_outputs.h"
#include "Solver_threads.h"
#include "Stats_json.h"
#include "Tool_mesh.h"
#include "Transparent_huge_pages.h"
#include "VTK_formats.h"

#include <sys/wait.h>
#include <unistd.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_orientation.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/Atomic_output_file.h>
#include <CGAL/Surface_mesh_parameterization/IO/Cylindrical_OBJ.h>
#include <CGAL/Surface_mesh_parameterization/IO/Cylindrical_PLY.h>
#include <CGAL/Surface_mesh_parameterization/IO/Vertex_attributes.h>
#include <CGAL/Surface_mesh_parameterization/IO/read_tubular_mesh.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>
#include <map>
#include <iostream>
#include <functional>
#include <memory>
#include <new>
#include <sstream>

namespace SMP = CGAL::Surface_mesh_parameterization;
using tool_mesh::Kernel;
using tool_mesh::Mesh;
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

/// What became of one input: a line of the batch summary.
struct Input_outcome
{
  std::string input, output;
  bool mapped = false;
  std::string message;
  double height = std::numeric_limits<double>::quiet_NaN();
  double symmetric_stretch = std::numeric_limits<double>::quiet_NaN();
  double seconds = 0;
};

nlohmann::ordered_json outcome_json(const Input_outcome& o)
{
  nlohmann::ordered_json j;
  j["input"] = o.input;
  j["status"] = o.mapped ? "mapped" : "failed";
  j["message"] = o.message;
  j["output"] = o.mapped ? nlohmann::ordered_json(o.output) : nlohmann::ordered_json();
  j["height"] = o.height;             // NaN comes out as null
  j["symmetric_stretch"] = o.symmetric_stretch;
  j["seconds"] = o.seconds;
  return j;
}

std::string lower_extension(const std::string& path)
{
  return SMP::internal::Cylindrical::lower_case_extension(path);
}

/// Reads a tube and its per-vertex arrays, by the extension.
SMP::IO::Tubular_mesh_reading read_input(const std::string& path, Mesh& mesh,
                                         std::vector<SMP::IO::Vertex_attribute>& attributes)
{
  const std::string ext = lower_extension(path);
  if(ext == "vtp" || ext == "vtk")
  {
    std::string no_vtk;
    if(const vtk_formats::Functions* vtk = vtk_formats::load(no_vtk))
      return vtk->read(path, mesh, attributes);
    SMP::IO::Tubular_mesh_reading r;
    r.check = SMP::internal::Cylindrical::make_defect(SMP::ERROR_EMPTY_MESH, SMP::Tube_defect::Empty_mesh,
                                                      "cannot read '" + path + "': ." + ext + " files need VTK, and " + no_vtk);
    return r;
  }
  return SMP::IO::read_tubular_mesh_with_attributes(path, mesh, attributes);
}

/// Maps `options.input` to `options.output` (and the other outputs asked for); fills
/// `outcome`; returns the exit status (0 or 1).
int map_one(const Command_line_options& options, Input_outcome& outcome)
{
  const auto started = std::chrono::steady_clock::now();
  outcome.input = options.input;
  outcome.output = options.output;
  auto failed = [&](const std::string& message) {
    outcome.message = message;
    outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if(!options.quiet || !options.batch())
      fail(message);
    return 1;
  };
  const std::string output_ext = lower_extension(options.output);
  std::string no_vtk;
  const vtk_formats::Functions* vtk = output_ext == "vtp" ? vtk_formats::load(no_vtk) : nullptr;
  if(output_ext == "vtp" && vtk == nullptr)
    return failed("cannot write '" + options.output + "': .vtp files need VTK, and " + no_vtk);

  auto start = std::chrono::steady_clock::now();
  Run_summary summary;
  summary.solver_threads = set_solver_threads(options.threads > 0 ? options.threads : idle_cores());
  summary.input = options.input;
  summary.method = options.method;
  summary.solver = SMP::internal::Cylindrical::Sparse_cholesky::name();
  summary.automatic_height = options.automatic_height;

  Mesh mesh;
  std::vector<SMP::IO::Vertex_attribute> attributes;
  const SMP::IO::Tubular_mesh_reading reading = read_input(options.input, mesh, attributes);
  summary.seconds.emplace_back("read_and_check", seconds_since(start));
  if(!reading.check.is_valid())
    return failed(std::string(SMP::cylindrical_error_message(reading.check.code)) + ": " + reading.check.message);
  const std::string attribute_problem = check_attribute_options(options, attributes);
  if(!attribute_problem.empty())
    return failed(attribute_problem);
  summary.repaired_edges = reading.repaired_edges;
  if(reading.repaired_edges > 0 && !options.quiet)
    std::cerr << "repaired: split " << reading.repaired_edges
              << " interior edges that joined two vertices of one boundary\n";

  // Open every output before computing, so an unwritable path fails early and cleanly.
  SMP::IO::Atomic_output_file obj(options.output, std::ios::out | std::ios::binary);
  if(!obj.is_open())
    return failed("cannot write '" + options.output + "'");
  const std::string sampling_problem = prepare_sampling_outputs(options);
  if(!sampling_problem.empty())
    return failed(sampling_problem);
  std::unique_ptr<SMP::IO::Atomic_output_file> json;
  if(!options.stats_json.empty())
  {
    json.reset(new SMP::IO::Atomic_output_file(options.stats_json));
    if(!json->is_open())
      return failed("cannot write '" + options.stats_json + "'");
  }

  auto uvmap = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  auto turns = mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  // deterministic: generated tubes start at v = 0; or the boundary nearest the point
  const halfedge_descriptor bhd =
    options.has_start_boundary
      ? SMP::nearest_border_halfedge(mesh, Kernel::Point_3(options.start_boundary[0], options.start_boundary[1],
                                                           options.start_boundary[2]))
      : SMP::first_boundary_halfedge(mesh);
  const auto weights = options.weights == "cotangent" ? SMP::Cylindrical_weights::Cotangent
                                                      : SMP::Cylindrical_weights::Mean_value;
  SMP::Cylindrical_parameterization_report report;
  SMP::Error_code code = SMP::OK;
  if(options.method == "harmonic")
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, decltype(turns)> parameterizer(
      turns, SMP::parameters::cylinder_height(options.height)
               .automatic_cylinder_height(options.automatic_height)
               .optimal_cylinder_height(options.optimal_height)
               .cylindrical_weights(weights));
    code = parameterizer.parameterize(mesh, bhd, uvmap);
    report = parameterizer.report();
  }
  else
  {
    Progress_bar bar(!options.quiet && !options.batch());
    SMP::Cylindrical_parameterizer_3<Mesh, decltype(turns)> parameterizer(
      turns, SMP::parameters::cylinder_height(options.height)
               .automatic_cylinder_height(options.automatic_height)
               .optimal_cylinder_height(options.optimal_height)
               .refresh_factor(options.refresh_factor)
               .number_of_threads(summary.solver_threads)
               .progress_callback(std::function<bool(double)>(std::ref(bar))));
    code = parameterizer.parameterize(mesh, bhd, uvmap);
    report = parameterizer.report();
  }
  for(const auto& phase : report.phase_seconds)
    summary.seconds.emplace_back(phase.first, phase.second);
  seconds_since(start);
  if(code != SMP::OK)
    return failed(std::string(SMP::cylindrical_error_message(code)) + ": " + report.message);
  // a rotation about the axis: the measures do not change
  if(options.has_angle_origin)
    SMP::rotate_cylindrical_map(
      mesh, uvmap, turns,
      SMP::nearest_boundary_vertex(mesh, bhd, Kernel::Point_3(options.angle_origin[0], options.angle_origin[1],
                                                              options.angle_origin[2])));

  summary.height = report.height;
  summary.height_mode = report.height_mode;
  summary.vertices = num_vertices(mesh);
  summary.faces = num_faces(mesh);
  summary.distortion = report.distortion;

  std::string write_error;
  bool written = false;
  if(output_ext == "ply")
    written = SMP::IO::write_cylindrical_PLY(obj.stream(), mesh, uvmap, turns, report.height, attributes);
  else if(output_ext == "vtp")
    written = vtk->write(obj.stream(), mesh, uvmap, turns, report.height, attributes, write_error);
  else
    written = SMP::IO::write_cylindrical_OBJ(obj.stream(), mesh, uvmap, turns);
  if(!written)
    return failed("writing '" + options.output + "' failed" + (write_error.empty() ? "" : ": " + write_error));
  summary.seconds.emplace_back("write", seconds_since(start));
  const std::string sampling_failure = write_sampling_outputs(options, mesh, uvmap, turns, report.height, attributes);
  if(!sampling_failure.empty())
    return failed(sampling_failure);
  if(!options.geometry_image.empty() || !options.remesh.empty() || options.texture)
    summary.seconds.emplace_back("sampling_outputs", seconds_since(start));
  double total = 0;
  for(const auto& s : summary.seconds)
    total += s.second;
  summary.seconds.emplace_back("total", total);
  if(json)
    write_stats_json(json->stream(), summary);
  if(!obj.commit() || (json && !json->commit()))
    return failed("writing the output failed");

  outcome.mapped = true;
  outcome.height = summary.height;
  outcome.symmetric_stretch = summary.distortion.symmetric_stretch;
  outcome.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::ostringstream said;
  said << "mapped " << summary.faces << " faces, height " << summary.height << ", symmetric stretch "
       << summary.distortion.symmetric_stretch;
  outcome.message = said.str();
  if(!options.quiet && !options.batch())
    std::cerr << "mapped " << summary.faces << " faces onto the cylinder of height " << summary.height << " ("
              << height_mode_description(summary.height_mode, options.method) << "; " << options.method
              << "): symmetric stretch " << summary.distortion.symmetric_stretch
              << ", L2 stretch " << summary.distortion.l2_stretch << ", " << summary.distortion.flipped_faces
              << " flipped faces, " << total << " s\nwrote " << options.output << "\n";
  return 0;
}

/// The options of input `i` of a batch: its outputs in the output folder, named by its stem.
Command_line_options batch_member(const Command_line_options& batch, std::size_t i)
{
  Command_line_options o = batch;
  o.input = batch.inputs[i];
  const std::string stem = std::filesystem::path(o.input).stem().string();
  const std::filesystem::path folder(batch.output_dir);
  o.output = (folder / (stem + "_cyl." + batch.output_format)).string();
  if(!batch.geometry_image.empty())
    o.geometry_image_output = (folder / stem).string();
  return o;
}

/// Maps every input of a batch, `options.jobs` at a time, each in a child process that
/// sends its outcome back as one JSON line through a pipe; a child that dies says so.
int run_batch(const Command_line_options& options)
{
  std::map<std::string, std::string> stems;
  for(const std::string& input : options.inputs)
  {
    const std::string stem = std::filesystem::path(input).stem().string();
    if(!stems.emplace(stem, input).second)
    {
      std::cerr << "cylindrical_parameterization: '" << stems[stem] << "' and '" << input
                << "' would write the same outputs (same stem '" << stem << "')\n";
      return 2;
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(options.output_dir, ec);
  if(!std::filesystem::is_directory(options.output_dir, ec))
    return fail("cannot create the output folder '" + options.output_dir + "'");
  std::unique_ptr<SMP::IO::Atomic_output_file> summary;
  if(!options.summary.empty())
  {
    summary.reset(new SMP::IO::Atomic_output_file(options.summary));
    if(!summary->is_open())
      return fail("cannot write '" + options.summary + "'");
  }
  const int threads_per_job = options.threads > 0 ? options.threads : std::max(1, idle_cores() / options.jobs);

  struct Running
  {
    std::size_t index;
    int pipe;
    std::chrono::steady_clock::time_point start;
  };
  std::map<pid_t, Running> running;
  std::vector<Input_outcome> outcomes(options.inputs.size());
  std::size_t next = 0;
  std::cout << std::flush;
  std::cerr << std::flush;
  while(next < options.inputs.size() || !running.empty())
  {
    while(next < options.inputs.size() && static_cast<int>(running.size()) < options.jobs)
    {
      int fds[2];
      if(pipe(fds) != 0)
        return fail("cannot create a pipe for the next input");
      const pid_t pid = fork();
      if(pid < 0)
        return fail("cannot start a process for '" + options.inputs[next] + "'");
      if(pid == 0)
      {
        close(fds[0]);
        Command_line_options member = batch_member(options, next);
        member.quiet = true;
        member.threads = threads_per_job; // the BLAS's and the progressive passes'
        Input_outcome outcome;
        int status = 1;
        try
        {
          status = map_one(member, outcome);
        }
        catch(const std::bad_alloc&)
        {
          outcome.message = "out of memory";
        }
        const std::string line = outcome_json(outcome).dump() + "\n";
        std::size_t sent = 0;
        while(sent < line.size())
        {
          const ssize_t n = write(fds[1], line.data() + sent, line.size() - sent);
          if(n <= 0)
            break;
          sent += static_cast<std::size_t>(n);
        }
        close(fds[1]);
        _exit(status); // not exit(): the parent's open outputs are not the child's to remove
      }
      close(fds[1]);
      running[pid] = {next, fds[0], std::chrono::steady_clock::now()};
      outcomes[next].input = options.inputs[next];
      ++next;
    }
    // The finished child's line: read the pipe to its end (the child has closed it).
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    const auto it = running.find(pid);
    if(pid < 0 || it == running.end())
      continue;
    std::string text;
    char buffer[4096];
    for(ssize_t n; (n = read(it->second.pipe, buffer, sizeof(buffer))) > 0;)
      text.append(buffer, static_cast<std::size_t>(n));
    close(it->second.pipe);
    Input_outcome& o = outcomes[it->second.index];
    const nlohmann::json line = nlohmann::json::parse(text, nullptr, false);
    if(!line.is_discarded() && line.is_object())
    {
      o.mapped = line.value("status", "") == "mapped";
      o.message = line.value("message", "");
      o.output = line["output"].is_string() ? line["output"].get<std::string>() : "";
      o.height = line["height"].is_number() ? line["height"].get<double>() : o.height;
      o.symmetric_stretch = line["symmetric_stretch"].is_number() ? line["symmetric_stretch"].get<double>()
                                                                    : o.symmetric_stretch;
    }
    else
      o.message = WIFSIGNALED(status) ? "the process mapping it died of signal " + std::to_string(WTERMSIG(status))
                                      : "the process mapping it ended without a result";
    o.mapped = o.mapped && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.start).count();
    if(!options.quiet)
      std::cerr << (o.mapped ? "ok     " : "FAILED ") << o.input << ": " << o.message << "\n";
    running.erase(it);
  }

  std::size_t failures = 0;
  for(const Input_outcome& o : outcomes)
  {
    failures += o.mapped ? 0 : 1;
    if(summary)
      summary->stream() << outcome_json(o).dump() << "\n";
  }
  if(summary && !summary->commit())
    return fail("writing '" + options.summary + "' failed");
  if(!options.quiet)
    std::cerr << outcomes.size() - failures << " of " << outcomes.size() << " inputs mapped into "
              << options.output_dir << "\n";
  return failures == 0 ? 0 : 1;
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
  if(options.batch())
    return run_batch(options);
  Input_outcome outcome;
  return map_one(options, outcome);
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
