// Page faults are a large part of a big run: on this VM a million-face harmonic map
// spent a quarter of its time in the kernel faulting in the factor and the arrays, 4 KiB
// at a time. glibc's malloc backs its memory with transparent huge pages (2 MiB) only
// when the tunable glibc.malloc.hugetlb=1 is set, and tunables are read when a process
// starts: the tool sets it and executes itself again, once. Measured on a quiet machine
// (benchmark/README.md): 1M faces 6.7 to 8.2 s -> 4.7 to 6.4 s, 50k faces 0.23 s -> 0.15
// to 0.20 s.
// A GLIBC_TUNABLES that already says glibc.malloc.hugetlb (=0 to opt out) is kept.
#ifndef CYLINDRICAL_PARAMETERIZATION_TRANSPARENT_HUGE_PAGES_H
#define CYLINDRICAL_PARAMETERIZATION_TRANSPARENT_HUGE_PAGES_H

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

/// Re-executes the program with glibc.malloc.hugetlb=1 unless the environment already
/// says; returns (and the run goes on as it is) if that is not possible.
inline void restart_with_transparent_huge_pages(char** argv)
{
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if(tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr)
    return;
  const bool had_tunables = tunables != nullptr;
  const std::string original = had_tunables ? tunables : "";
  const std::string value = (original.empty() ? std::string() : original + ":") + "glibc.malloc.hugetlb=1";
  if(setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0)
    return;
  execv("/proc/self/exe", argv);
  // exec failed: run as we are, with the environment the caller gave
  if(had_tunables)
    setenv("GLIBC_TUNABLES", original.c_str(), 1);
  else
    unsetenv("GLIBC_TUNABLES");
}

#endif // CYLINDRICAL_PARAMETERIZATION_TRANSPARENT_HUGE_PAGES_H
