// How many threads the dense kernels under CHOLMOD may use. The project installs the
// serial OpenBLAS (cmake/install_dependencies.sh), for which this is moot; a threaded
// BLAS found instead (Debian's libopenblas0-pthread or -openmp) spins its threads while
// they wait for work: on a machine whose cores are busy they wait on each other, and here
// a 500k-unknown factorization took 28.7 s on two threads against 4.8 s on one (load 3 on
// 2 cores). The tool gives BLAS and OpenMP the cores that are idle when it starts, at
// least one, unless the user says how many. (A threaded BLAS also changes the last bits
// of the map with the thread count.)
#ifndef CYLINDRICAL_PARAMETERIZATION_SOLVER_THREADS_H
#define CYLINDRICAL_PARAMETERIZATION_SOLVER_THREADS_H

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <thread>

/// The cores not busy now: the core count minus the one-minute load average, at least 1.
inline int idle_cores()
{
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  double load = 0;
  if(getloadavg(&load, 1) != 1)
    return 1;
  return std::max(1, cores - static_cast<int>(std::lround(load)));
}

/// Sets the thread count of OpenBLAS and of OpenMP, where the process has them (looked
/// up at run time: another BLAS, or none, is left alone). Returns the count set.
inline int set_solver_threads(int threads)
{
  using Setter = void (*)(int);
  for(const char* name : {"openblas_set_num_threads", "omp_set_num_threads"})
    if(const auto set = reinterpret_cast<Setter>(dlsym(RTLD_DEFAULT, name)))
      set(threads);
  return threads;
}

#endif // CYLINDRICAL_PARAMETERIZATION_SOLVER_THREADS_H
