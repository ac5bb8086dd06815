// The pictures of the manual's sampling section, from one program: a knot and a spring
// tube mapped by the progressive parameterizer at the automatic height, their iso-line texture set (OBJ + MTL + PNG)
// with a rendering of the textured surface, the normal map and the false-colour
// geometry image, and the unrolled domain coloured by stretch (SVG; the harmonic map's too).
//   sampling_pictures OUTPUT_FOLDER
// The rendering is a small z-buffer rasterizer (orthographic, Lambert shading, 3x3
// supersampling) so the pictures can be checked without a 3D viewer.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Cylinder_domain_traits.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_geometry_image.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Cylindrical_point_location.h>
#include <CGAL/Surface_mesh_parameterization/Harmonic_cylindrical_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/IO/Atomic_output_file.h>
#include <CGAL/Surface_mesh_parameterization/IO/Geometry_image_files.h>
#include <CGAL/Surface_mesh_parameterization/IO/Iso_line_texture.h>
#include <CGAL/Surface_mesh_parameterization/IO/Unrolled_domain_SVG.h>
#include <CGAL/Surface_mesh_parameterization/Tubular_surface_generators.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace SMP = CGAL::Surface_mesh_parameterization;
using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using UV_map = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Turns_map = Mesh::Property_map<Mesh::Halfedge_index, int>;
using Vec3 = std::array<double, 3>;

namespace {

struct Mapped
{
  Mesh mesh;
  UV_map uv;
  Turns_map turns;
  double height = 0;
};

// Maps `m` at the automatic height, by the progressive method or the harmonic one.
bool map_it(Mapped& m, bool progressive = true)
{
  m.uv = m.mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  m.turns = m.mesh.add_property_map<Mesh::Halfedge_index, int>("h:turns", 0).first;
  const auto np = SMP::parameters::automatic_cylinder_height(true);
  const auto bhd = SMP::first_boundary_halfedge(m.mesh);
  SMP::Error_code code;
  SMP::Cylindrical_parameterization_report report;
  if(progressive)
  {
    SMP::Cylindrical_parameterizer_3<Mesh, Turns_map> parameterizer(m.turns, np);
    code = parameterizer.parameterize(m.mesh, bhd, m.uv);
    report = parameterizer.report();
  }
  else
  {
    SMP::Harmonic_cylindrical_parameterizer_3<Mesh, Turns_map> parameterizer(m.turns, np);
    code = parameterizer.parameterize(m.mesh, bhd, m.uv);
    report = parameterizer.report();
  }
  if(code != SMP::OK)
  {
    std::cerr << "the map failed: " << report.message << "\n";
    return false;
  }
  m.height = report.height;
  return true;
}

template <class Writer>
bool write_file(const std::string& path, Writer&& writer)
{
  SMP::IO::Atomic_output_file file(path, std::ios::out | std::ios::binary);
  if(!file.is_open() || !writer(file.stream()) || !file.commit())
  {
    std::cerr << "cannot write " << path << "\n";
    return false;
  }
  std::cout << "wrote " << path << "\n";
  return true;
}

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 unit(const Vec3& a)
{
  const double l = std::sqrt(dot(a, a));
  return {a[0] / l, a[1] / l, a[2] / l};
}

// Renders the mesh textured by `texture` through the map, seen from `eye_direction`.
std::vector<unsigned char> render(const Mapped& m, const SMP::IO::Iso_line_texture& texture, const Vec3& eye_direction,
                                  int width, int height)
{
  using Traits = SMP::Cylinder_domain_traits;
  const int ss = 3, W = width * ss, H = height * ss;
  const Vec3 back = unit(eye_direction); // from the scene toward the eye
  const Vec3 right = unit(cross({0, 0, 1}, back));
  const Vec3 up = cross(back, right);
  const Vec3 light = unit({0.4 * right[0] + 0.6 * up[0] + back[0], 0.4 * right[1] + 0.6 * up[1] + back[1],
                           0.4 * right[2] + 0.6 * up[2] + back[2]});
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  for(auto v : vertices(m.mesh))
  {
    const auto& p = m.mesh.point(v);
    const Vec3 q{p.x(), p.y(), p.z()};
    lo[0] = std::min(lo[0], dot(q, right)), hi[0] = std::max(hi[0], dot(q, right));
    lo[1] = std::min(lo[1], dot(q, up)), hi[1] = std::max(hi[1], dot(q, up));
  }
  const double scale = 0.92 * std::min(W / (hi[0] - lo[0]), H / (hi[1] - lo[1]));
  const double cx = 0.5 * (lo[0] + hi[0]), cy = 0.5 * (lo[1] + hi[1]);
  // area-weighted vertex normals, for smooth shading
  std::vector<Vec3> normal(num_vertices(m.mesh), Vec3{0, 0, 0});
  for(auto f : faces(m.mesh))
  {
    const auto h = halfedge(f, m.mesh);
    const Mesh::Vertex_index vs[3] = {source(h, m.mesh), target(h, m.mesh), target(next(h, m.mesh), m.mesh)};
    Vec3 q[3];
    for(int i = 0; i < 3; ++i)
      q[i] = {m.mesh.point(vs[i]).x(), m.mesh.point(vs[i]).y(), m.mesh.point(vs[i]).z()};
    const Vec3 n = cross(sub(q[1], q[0]), sub(q[2], q[0]));
    for(const auto v : vs)
      for(int c = 0; c < 3; ++c)
        normal[std::size_t(v)][c] += n[c];
  }
  std::vector<double> depth(std::size_t(W) * H, -HUGE_VAL);
  std::vector<float> colour(3 * std::size_t(W) * H, 1.0f);
  auto texel = [&texture](double s, double t, int c) {
    const double x = Traits::wrap(s) * texture.width - 0.5;
    const double y = std::min(1.0, std::max(0.0, 1 - t)) * (texture.height - 1);
    const int x0 = int(std::floor(x)), y0 = std::min(texture.height - 2, int(y));
    const double fx = x - x0, fy = y - y0;
    auto at = [&](int xi, int yi) {
      xi = (xi % texture.width + texture.width) % texture.width; // pixel columns wrap
      return texture.rgb[3 * (std::size_t(xi) + std::size_t(texture.width) * yi) + c] / 255.0;
    };
    return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) + fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
  };
  for(auto f : faces(m.mesh))
  {
    const auto h = halfedge(f, m.mesh);
    const Mesh::Vertex_index vs[3] = {source(h, m.mesh), target(h, m.mesh), target(next(h, m.mesh), m.mesh)};
    const Mesh::Halfedge_index hs[2] = {h, next(h, m.mesh)};
    Vec3 q[3];
    double x[3], y[3], z[3], s[3], t[3];
    for(int i = 0; i < 3; ++i)
    {
      const auto& p = m.mesh.point(vs[i]);
      q[i] = {p.x(), p.y(), p.z()};
      x[i] = (dot(q[i], right) - cx) * scale + 0.5 * W;
      y[i] = 0.5 * H - (dot(q[i], up) - cy) * scale;
      z[i] = dot(q[i], back);
      t[i] = m.uv[vs[i]].y() / m.height;
    }
    s[0] = m.uv[vs[0]].x();
    for(int i = 1; i < 3; ++i)
      s[i] = Traits::lift(s[i - 1], m.uv[vs[i - 1]].x(), m.uv[vs[i]].x(), m.turns[hs[i - 1]]);
    const Vec3 n[3] = {normal[std::size_t(vs[0])], normal[std::size_t(vs[1])], normal[std::size_t(vs[2])]};
    const double d = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if(d == 0)
      continue;
    const int x0 = std::max(0, int(std::floor(std::min({x[0], x[1], x[2]})))),
              x1 = std::min(W - 1, int(std::ceil(std::max({x[0], x[1], x[2]}))));
    const int y0 = std::max(0, int(std::floor(std::min({y[0], y[1], y[2]})))),
              y1 = std::min(H - 1, int(std::ceil(std::max({y[0], y[1], y[2]}))));
    for(int py = y0; py <= y1; ++py)
      for(int px = x0; px <= x1; ++px)
      {
        const double X = px + 0.5, Y = py + 0.5;
        const double b0 = ((x[1] - X) * (y[2] - Y) - (x[2] - X) * (y[1] - Y)) / d;
        const double b1 = ((x[2] - X) * (y[0] - Y) - (x[0] - X) * (y[2] - Y)) / d;
        const double b2 = 1 - b0 - b1;
        if(b0 < 0 || b1 < 0 || b2 < 0)
          continue;
        const double depth_here = b0 * z[0] + b1 * z[1] + b2 * z[2];
        const std::size_t k = std::size_t(px) + std::size_t(W) * py;
        if(depth_here <= depth[k])
          continue;
        depth[k] = depth_here;
        const double ts = b0 * s[0] + b1 * s[1] + b2 * s[2], tt = b0 * t[0] + b1 * t[1] + b2 * t[2];
        const Vec3 nk = unit({b0 * n[0][0] + b1 * n[1][0] + b2 * n[2][0], b0 * n[0][1] + b1 * n[1][1] + b2 * n[2][1],
                              b0 * n[0][2] + b1 * n[1][2] + b2 * n[2][2]});
        const double shade = 0.3 + 0.7 * std::abs(dot(nk, light));
        for(int c = 0; c < 3; ++c)
          colour[3 * k + c] = float(shade * texel(ts, tt, c));
      }
  }
  std::vector<unsigned char> rgb(3 * std::size_t(width) * height);
  for(int py = 0; py < height; ++py)
    for(int px = 0; px < width; ++px)
      for(int c = 0; c < 3; ++c)
      {
        double sum = 0;
        for(int a = 0; a < ss; ++a)
          for(int b = 0; b < ss; ++b)
            sum += colour[3 * (std::size_t(px * ss + a) + std::size_t(W) * (py * ss + b)) + c];
        rgb[3 * (std::size_t(px) + std::size_t(width) * py) + c] =
          static_cast<unsigned char>(std::lround(255 * std::min(1.0, sum / (ss * ss))));
      }
  return rgb;
}

bool write_png(const std::string& path, int width, int height, const std::vector<unsigned char>& rgb)
{
  return write_file(path, [&](std::ostream& os) {
    return SMP::internal::Cylindrical::write_rgb8_png(os, width, height, rgb.data());
  });
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 2)
  {
    std::cerr << "usage: sampling_pictures OUTPUT_FOLDER\n";
    return 2;
  }
  const std::string folder = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  bool ok = true;

  // The knot: iso-lines on the surface, geometry image and normal map.
  Mapped knot;
  SMP::make_tube(SMP::Tube_shape::Knot, 40000, knot.mesh);
  if(!map_it(knot))
    return 1;
  std::cout << "knot: " << num_faces(knot.mesh) << " faces, height " << knot.height << "\n";
  SMP::IO::Iso_line_texture_parameters lines;
  lines.width = 1024;
  lines.u_lines = 12;
  lines.line_width = 8;
  const SMP::IO::Iso_line_texture texture = SMP::IO::make_iso_line_texture(knot.height, lines);
  ok = ok && write_png(folder + "/knot_isolines.png", texture.width, texture.height, texture.rgb);
  ok = ok && write_file(folder + "/knot.mtl", [&](std::ostream& os) {
         return SMP::IO::write_iso_line_MTL(os, "cylindrical_isolines", "knot_isolines.png");
       });
  ok = ok && write_file(folder + "/knot_textured.obj", [&](std::ostream& os) {
         return SMP::IO::write_textured_cylindrical_OBJ(os, knot.mesh, knot.uv, knot.turns, knot.height, "knot.mtl");
       });
  ok = ok && write_png(folder + "/knot_isolines_render.png", 720, 560,
                       render(knot, texture, {0.25, -0.35, 1.0}, 720, 560));

  const SMP::Cylindrical_point_location<Mesh> locator(knot.mesh, knot.uv, knot.turns, knot.height);
  const SMP::Cylindrical_geometry_image image = SMP::make_cylindrical_geometry_image(locator, 129, 1025);
  ok = ok && write_file(folder + "/knot_positions.png", [&](std::ostream& os) {
         return SMP::IO::write_geometry_image_PNG(os, image);
       });
  ok = ok && write_file(folder + "/knot_normals.png", [&](std::ostream& os) {
         return SMP::IO::write_normal_map_PNG(os, image, SMP::geometry_image_normals(image));
       });
  const SMP::Cylindrical_geometry_image coarse = SMP::make_cylindrical_geometry_image(locator, 65, 513);
  std::cout << "knot remesh of 65x513 samples: " << SMP::count_flipped_remesh_triangles(locator, coarse)
            << " flipped triangles\n";

  // A spring of one turn and a quarter: the unrolled domain coloured by stretch, for the
  // progressive map and the harmonic one on one colour scale.
  Mapped spring, harmonic_spring;
  SMP::make_spring_tube(spring.mesh, 1.25, 2.0, 0.8, 2.0, 20, 0);
  harmonic_spring.mesh = spring.mesh;
  if(!map_it(spring) || !map_it(harmonic_spring, false))
    return 1;
  std::cout << "spring: " << num_faces(spring.mesh) << " faces, height " << spring.height << "\n";
  SMP::IO::Unrolled_domain_SVG_parameters drawing;
  drawing.width = 260;
  drawing.stretch_range = 1.25;
  ok = ok && write_file(folder + "/spring_domain.svg", [&](std::ostream& os) {
         return SMP::IO::write_unrolled_domain_SVG(os, spring.mesh, spring.uv, spring.turns, spring.height, drawing);
       });
  ok = ok && write_file(folder + "/spring_domain_harmonic.svg", [&](std::ostream& os) {
         return SMP::IO::write_unrolled_domain_SVG(os, harmonic_spring.mesh, harmonic_spring.uv, harmonic_spring.turns,
                                                   harmonic_spring.height, drawing);
       });
  const SMP::IO::Iso_line_texture spring_texture = SMP::IO::make_iso_line_texture(spring.height, lines);
  ok = ok && write_png(folder + "/spring_isolines_render.png", 640, 560,
                       render(spring, spring_texture, {0.3, -1.0, 0.55}, 640, 560));
  return ok ? 0 : 1;
}
