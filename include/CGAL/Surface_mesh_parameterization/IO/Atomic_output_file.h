// An output file that appears whole or not at all: written to a temporary file beside
// the target, renamed over it on `commit()`, removed if never committed. Bad input or a
// failure half-way never leaves a half-written result behind, and neither does an
// interrupted program that calls `remove_uncommitted_output_files()` from its signal
// handler.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATOMIC_OUTPUT_FILE_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATOMIC_OUTPUT_FILE_H

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace CGAL {
namespace Surface_mesh_parameterization {

#ifndef DOXYGEN_RUNNING
namespace internal {
namespace Cylindrical {

/// The temporary files of the live `Atomic_output_file`s, for a signal handler: lock-free
/// slots holding the paths' characters (owned by the objects), so that removing them is
/// async-signal-safe. A file that finds no free slot is still removed by its destructor.
constexpr int uncommitted_slots = 64;

inline std::atomic<const char*>* uncommitted_files()
{
  static std::atomic<const char*> slots[uncommitted_slots] = {};
  return slots;
}

inline int register_uncommitted(const char* path)
{
  for(int i = 0; i < uncommitted_slots; ++i)
  {
    const char* empty = nullptr;
    if(uncommitted_files()[i].compare_exchange_strong(empty, path))
      return i;
  }
  return -1;
}

inline void unregister_uncommitted(int slot)
{
  if(slot >= 0)
    uncommitted_files()[slot].store(nullptr);
}

} // namespace Cylindrical
} // namespace internal
#endif

namespace IO {

/// \ingroup PkgCylindricalParameterizationIO
/// \brief removes the temporary files of every `Atomic_output_file` not yet committed.
/// Async-signal-safe: call it from a handler of `SIGINT` or `SIGTERM`, then `_exit()`,
/// so that an interrupted program leaves nothing behind.
inline void remove_uncommitted_output_files()
{
  for(int i = 0; i < internal::Cylindrical::uncommitted_slots; ++i)
    if(const char* path = internal::Cylindrical::uncommitted_files()[i].load())
      ::unlink(path);
}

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
    if(std::filesystem::is_directory(path, ignored))
      return;
    m_slot = internal::Cylindrical::register_uncommitted(m_temporary.c_str());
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
    internal::Cylindrical::unregister_uncommitted(m_slot);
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
    internal::Cylindrical::unregister_uncommitted(m_slot);
    m_slot = -1;
    return true;
  }

private:
  std::string m_path, m_temporary;
  std::ofstream m_stream;
  bool m_committed = false;
  int m_slot = -1;
};

} // namespace IO
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_IO_ATOMIC_OUTPUT_FILE_H
