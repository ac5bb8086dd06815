// NumPy arrays in and out. Inputs are read where they lie, through their strides (C or
// Fortran order, any integer dtype for indices): the one copy made is into the soup the
// mesh is built from. Every shape, dtype and index is checked here, before any work,
// and raises ValueError. Outputs are C++ vectors handed over to NumPy without a copy.
#ifndef CYLINDRICAL_PYTHON_ARRAYS_H
#define CYLINDRICAL_PYTHON_ARRAYS_H

#include "errors.h"

#include <cstring>
#include <limits>
#include <string>
#include <utility>

namespace cylindrical_python {

inline std::string shape_text(const py::array& a)
{
  std::string s = "(";
  for(py::ssize_t d = 0; d < a.ndim(); ++d)
    s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

/// `object` as an array of `rows x cols` (rows = -1: any); `what` names it in messages.
inline py::array as_matrix(const py::handle& object, py::ssize_t rows, py::ssize_t cols, const char* what)
{
  if(!py::isinstance<py::array>(object))
    raise_value_error(std::string(what) + " must be a NumPy array, not " +
                      std::string(py::str(py::type::of(object).attr("__name__"))));
  py::array a = py::reinterpret_borrow<py::array>(object);
  if(a.ndim() != 2 || a.shape(1) != cols || (rows >= 0 && a.shape(0) != rows))
    raise_value_error(std::string(what) + " must have shape (" + (rows >= 0 ? std::to_string(rows) : "n") +
                      ", " + std::to_string(cols) + "), not " + shape_text(a));
  return a;
}

/// Element (i, j) of a 2-d array of `T`, through its strides.
template <class T>
T element(const py::array& a, py::ssize_t i, py::ssize_t j)
{
  T x;
  std::memcpy(&x, static_cast<const char*>(a.data()) + i * a.strides(0) + j * a.strides(1), sizeof(T));
  return x;
}

/// A real matrix as doubles, row by row. float64 is read in place; other real dtypes
/// (float32, integers) are converted by NumPy first; anything else is refused.
inline std::vector<double> read_real_matrix(const py::handle& object, py::ssize_t rows, py::ssize_t cols,
                                            const char* what)
{
  py::array a = as_matrix(object, rows, cols, what);
  const char kind = a.dtype().kind();
  if(kind != 'f' && kind != 'i' && kind != 'u')
    raise_value_error(std::string(what) + " must be a float array, not " + std::string(py::str(py::handle(a.dtype()))));
  if(!a.dtype().is(py::dtype::of<double>()))
    a = py::array_t<double, py::array::forcecast>::ensure(a);
  std::vector<double> out(static_cast<std::size_t>(a.shape(0) * cols));
  for(py::ssize_t i = 0; i < a.shape(0); ++i)
    for(py::ssize_t j = 0; j < cols; ++j)
      out[static_cast<std::size_t>(i * cols + j)] = element<double>(a, i, j);
  return out;
}

/// An integer matrix of any integer dtype (native byte order) as int64, row by row.
inline std::vector<std::int64_t> read_integer_matrix(const py::handle& object, py::ssize_t rows, py::ssize_t cols,
                                                     const char* what)
{
  py::array a = as_matrix(object, rows, cols, what);
  const py::dtype dt = a.dtype();
  const char kind = dt.kind();
  if(kind != 'i' && kind != 'u')
    raise_value_error(std::string(what) + " must be an integer array, not " + std::string(py::str(py::handle(dt))));
  if(dt.attr("isnative").cast<bool>() == false)
    a = py::reinterpret_steal<py::array>(a.attr("astype")(dt.attr("newbyteorder")("=")).release());
  const py::ssize_t n = a.shape(0);
  std::vector<std::int64_t> out(static_cast<std::size_t>(n * cols));
  const py::ssize_t size = dt.itemsize();
  auto read = [&](auto tag) {
    using T = decltype(tag);
    for(py::ssize_t i = 0; i < n; ++i)
      for(py::ssize_t j = 0; j < cols; ++j)
      {
        const T x = element<T>(a, i, j);
        if constexpr(std::is_unsigned<T>::value && sizeof(T) == 8)
          if(x > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
            raise_value_error(std::string(what) + "[" + std::to_string(i) + ", " + std::to_string(j) + "] = " +
                              std::to_string(x) + " is out of range");
        out[static_cast<std::size_t>(i * cols + j)] = static_cast<std::int64_t>(x);
      }
  };
  if(kind == 'i')
    size == 1 ? read(std::int8_t()) : size == 2 ? read(std::int16_t()) : size == 4 ? read(std::int32_t()) : read(std::int64_t());
  else
    size == 1 ? read(std::uint8_t()) : size == 2 ? read(std::uint16_t()) : size == 4 ? read(std::uint32_t()) : read(std::uint64_t());
  return out;
}

/// `vertices` (n, 3) and `faces` (m, 3) as a soup; every index in [0, n).
inline Soup read_soup(const py::handle& vertices, const py::handle& faces)
{
  const std::vector<double> xyz = read_real_matrix(vertices, -1, 3, "vertices");
  const std::vector<std::int64_t> ids = read_integer_matrix(faces, -1, 3, "faces");
  Soup soup;
  const std::size_t n = xyz.size() / 3, m = ids.size() / 3;
  soup.points.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
    soup.points.emplace_back(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  soup.triangles.resize(m);
  for(std::size_t k = 0; k < ids.size(); ++k)
  {
    if(ids[k] < 0 || static_cast<std::uint64_t>(ids[k]) >= n)
      raise_value_error("faces[" + std::to_string(k / 3) + ", " + std::to_string(k % 3) + "] = " +
                        std::to_string(ids[k]) + " is not a vertex index (there are " + std::to_string(n) +
                        " vertices)");
    soup.triangles[k / 3][k % 3] = static_cast<std::size_t>(ids[k]);
  }
  return soup;
}

/// A vector handed to NumPy without a copy: the array owns it.
template <class T>
py::array to_numpy(std::vector<T>&& values, std::vector<py::ssize_t> shape)
{
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>(shape, owned->data(), owner);
}

} // namespace cylindrical_python

#endif // CYLINDRICAL_PYTHON_ARRAYS_H
