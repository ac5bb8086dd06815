// Runs a function in a child process and hands back the bytes it produced, so that a
// crash of third-party code that trusts its input (VTK's legacy reader does) becomes an
// error message instead of the end of the caller's process. POSIX only: elsewhere, or
// when no process can be started, the function runs in the calling process.
#ifndef CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_ISOLATED_CALL_H
#define CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_ISOLATED_CALL_H

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>
#define CGAL_CYLINDRICAL_HAS_FORK 1
#endif

namespace CGAL {
namespace Surface_mesh_parameterization {
namespace internal {
namespace Cylindrical {

/// What `run_isolated` got back.
struct Isolated_result
{
  bool completed = false; ///< the function returned; `bytes` is what it returned
  std::string bytes;
  std::string failure;    ///< otherwise, how the child ended ("crashed with signal 11 (...)")
};

/// \brief runs `produce(in_child)` (a callable returning `std::string`) in a child process
/// and returns its bytes; a child that crashes, throws or is killed gives `completed == false`.
/// The child writes to a pipe that the parent drains before it waits, so any size works.
/// `in_child` is false when `produce` runs in the calling process instead: only a child may
/// change process-wide settings (no thread pool survives a fork, so a child must not use one
/// the parent started).
template <class Produce>
Isolated_result run_isolated(Produce&& produce)
{
  Isolated_result result;
#ifdef CGAL_CYLINDRICAL_HAS_FORK
  int fds[2];
  if(::pipe(fds) == 0)
  {
    const pid_t pid = ::fork();
    if(pid == 0)
    {
      ::close(fds[0]);
      int status = 0;
      try
      {
        const std::string bytes = produce(true);
        for(std::size_t done = 0; done < bytes.size();)
        {
          const ssize_t n = ::write(fds[1], bytes.data() + done, bytes.size() - done);
          if(n < 0 && errno == EINTR)
            continue;
          if(n <= 0)
          {
            status = 3;
            break;
          }
          done += static_cast<std::size_t>(n);
        }
      }
      catch(...)
      {
        status = 2;
      }
      ::close(fds[1]);
      ::_exit(status); // no destructors or atexit handlers of the parent's copy
    }
    ::close(fds[1]);
    if(pid > 0)
    {
      char buffer[1 << 16];
      for(;;)
      {
        const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
        if(n < 0 && errno == EINTR)
          continue;
        if(n <= 0)
          break;
        result.bytes.append(buffer, static_cast<std::size_t>(n));
      }
      ::close(fds[0]);
      int status = 0;
      while(::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
      if(WIFEXITED(status) && WEXITSTATUS(status) == 0)
        result.completed = true;
      else if(WIFSIGNALED(status))
        result.failure = "crashed with signal " + std::to_string(WTERMSIG(status)) + " (" +
                         std::string(::strsignal(WTERMSIG(status))) + ")";
      else
        result.failure = WIFEXITED(status) && WEXITSTATUS(status) == 2 ? "failed with an exception"
                                                                     : "ended abnormally";
      if(!result.completed)
        result.bytes.clear();
      return result;
    }
    ::close(fds[0]);
  }
#endif
  result.bytes = produce(false);
  result.completed = true;
  return result;
}

/// Appends plain values and vectors of them to a byte string, for `run_isolated`.
class Byte_writer
{
public:
  template <class T>
  void put(const T& value)
  {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  template <class T>
  void put(const std::vector<T>& values)
  {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    put(static_cast<std::uint64_t>(values.size()));
    if(!values.empty())
      bytes.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void put(const std::string& text)
  {
    put(static_cast<std::uint64_t>(text.size()));
    bytes.append(text);
  }
  std::string bytes;
};

/// Reads back what `Byte_writer` wrote; every `get` fails (returns false) past the end.
class Byte_reader
{
public:
  explicit Byte_reader(const std::string& bytes) : m_bytes(bytes) {}
  template <class T>
  bool get(T& value)
  {
    if(m_bytes.size() - m_at < sizeof(T))
      return false;
    std::memcpy(&value, m_bytes.data() + m_at, sizeof(T));
    m_at += sizeof(T);
    return true;
  }
  template <class T>
  bool get(std::vector<T>& values)
  {
    std::uint64_t n = 0;
    if(!get(n) || n > (m_bytes.size() - m_at) / sizeof(T))
      return false;
    values.resize(static_cast<std::size_t>(n));
    if(n > 0)
      std::memcpy(values.data(), m_bytes.data() + m_at, values.size() * sizeof(T));
    m_at += values.size() * sizeof(T);
    return true;
  }
  bool get(std::string& text)
  {
    std::uint64_t n = 0;
    if(!get(n) || n > m_bytes.size() - m_at)
      return false;
    text.assign(m_bytes, m_at, static_cast<std::size_t>(n));
    m_at += static_cast<std::size_t>(n);
    return true;
  }

private:
  const std::string& m_bytes;
  std::size_t m_at = 0;
};

} // namespace Cylindrical
} // namespace internal
} // namespace Surface_mesh_parameterization
} // namespace CGAL

#endif // CGAL_SURFACE_MESH_PARAMETERIZATION_INTERNAL_CYLINDRICAL_ISOLATED_CALL_H
