// An output file that appears whole or not at all: written to a temporary file beside
// the target, renamed over it on `commit()`, removed if never committed. Bad input or a
// failure half-way never leaves a half-written result behind.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATOMIC_OUTPUT_FILE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATOMIC_OUTPUT_FILE_H

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <fstream>
#include <string>

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
/// A file written through `stream()` and published by `commit()`.
class Atomic_output_file
{
public:
  /// opens `path + ".partial"` for writing; nothing appears at `path` before `commit()`
  explicit Atomic_output_file(const std::string& path, std::ios::openmode mode = std::ios::out)
    : m_path(path), m_temporary(path + ".partial")
  {
    // A directory cannot be renamed over: refuse it now rather than after the work.
    std::error_code ignored;
    if(!std::filesystem::is_directory(path, ignored))
      m_stream.open(m_temporary, mode | std::ios::trunc);
  }
  Atomic_output_file(const Atomic_output_file&) = delete;
  Atomic_output_file& operator=(const Atomic_output_file&) = delete;
  ~Atomic_output_file()
  {
    if(!m_committed)
    {
      m_stream.close();
      std::remove(m_temporary.c_str());
    }
  }

  /// false when the temporary file could not be created (unwritable folder, ...) or the
  /// path is a directory
  bool is_open() const { return m_stream.is_open(); }
  /// the stream to write to
  std::ofstream& stream() { return m_stream; }
  /// the final path
  const std::string& path() const { return m_path; }

  /// flushes, closes and renames the file into place; false on any failure
  bool commit()
  {
    m_stream.flush();
    const bool written = m_stream.good();
    m_stream.close();
    if(!written || std::rename(m_temporary.c_str(), m_path.c_str()) != 0)
    {
      std::remove(m_temporary.c_str());
      return false;
    }
    m_committed = true;
    return true;
  }

private:
  std::string m_path, m_temporary;
  std::ofstream m_stream;
  bool m_committed = false;
};

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATOMIC_OUTPUT_FILE_H
