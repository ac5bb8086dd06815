// Two doubles computed at once: an SSE2 register, or a plain pair without SSE2, with the
// IEEE operations lane by lane, so the same numbers either way. What the package's
// two-at-a-time kernels are written with (Free_corner_batch.h, Block_ldlt.h).
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_DOUBLE_PAIR_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_DOUBLE_PAIR_H

#include <cmath>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

namespace double_pair {

#ifdef __SSE2__
struct Pair
{
  __m128d v;
};
inline Pair load(const double* p) { return {_mm_loadu_pd(p)}; }
inline Pair make(double first, double second) { return {_mm_set_pd(second, first)}; }
inline Pair broadcast(double x) { return {_mm_set1_pd(x)}; }
inline void store(double* p, Pair a) { _mm_storeu_pd(p, a.v); }
inline Pair operator+(Pair a, Pair b) { return {_mm_add_pd(a.v, b.v)}; }
inline Pair operator-(Pair a, Pair b) { return {_mm_sub_pd(a.v, b.v)}; }
inline Pair operator*(Pair a, Pair b) { return {_mm_mul_pd(a.v, b.v)}; }
inline Pair operator/(Pair a, Pair b) { return {_mm_div_pd(a.v, b.v)}; }
inline Pair abs(Pair a) { return {_mm_andnot_pd(_mm_set1_pd(-0.0), a.v)}; }
inline Pair sqrt(Pair a) { return {_mm_sqrt_pd(a.v)}; }
inline Pair operator-(Pair a) { return {_mm_xor_pd(_mm_set1_pd(-0.0), a.v)}; }
/// lane by lane `a < b ? a : b`, as `std::min(b, a)`: `b` when either is NaN
inline Pair min(Pair a, Pair b) { return {_mm_min_pd(a.v, b.v)}; }
/// lane by lane `m < 0 ? a : b`
inline Pair if_negative(Pair m, Pair a, Pair b)
{
  const __m128d mask = _mm_cmplt_pd(m.v, _mm_setzero_pd());
  return {_mm_or_pd(_mm_and_pd(mask, a.v), _mm_andnot_pd(mask, b.v))};
}
#else
struct Pair
{
  double v[2];
};
inline Pair load(const double* p) { return {{p[0], p[1]}}; }
inline Pair make(double first, double second) { return {{first, second}}; }
inline Pair broadcast(double x) { return {{x, x}}; }
inline void store(double* p, Pair a) { p[0] = a.v[0]; p[1] = a.v[1]; }
inline Pair operator+(Pair a, Pair b) { return {{a.v[0] + b.v[0], a.v[1] + b.v[1]}}; }
inline Pair operator-(Pair a, Pair b) { return {{a.v[0] - b.v[0], a.v[1] - b.v[1]}}; }
inline Pair operator*(Pair a, Pair b) { return {{a.v[0] * b.v[0], a.v[1] * b.v[1]}}; }
inline Pair operator/(Pair a, Pair b) { return {{a.v[0] / b.v[0], a.v[1] / b.v[1]}}; }
inline Pair abs(Pair a) { return {{std::abs(a.v[0]), std::abs(a.v[1])}}; }
inline Pair sqrt(Pair a) { return {{std::sqrt(a.v[0]), std::sqrt(a.v[1])}}; }
inline Pair operator-(Pair a) { return {{-a.v[0], -a.v[1]}}; }
inline Pair min(Pair a, Pair b) { return {{a.v[0] < b.v[0] ? a.v[0] : b.v[0], a.v[1] < b.v[1] ? a.v[1] : b.v[1]}}; }
inline Pair if_negative(Pair m, Pair a, Pair b) { return {{m.v[0] < 0 ? a.v[0] : b.v[0], m.v[1] < 0 ? a.v[1] : b.v[1]}}; }
#endif

} // namespace double_pair

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_DOUBLE_PAIR_H
