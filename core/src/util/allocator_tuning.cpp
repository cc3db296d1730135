// SPDX-License-Identifier: AGPL-3.0-or-later
// glibc malloc tunables for large transient grid buffers, applied by one re-exec (see
// allocator_tuning.hpp for the measurements).
#include "splinewave/util/allocator_tuning.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__GLIBC__) && defined(__linux__)
#include <unistd.h>
#endif

namespace splinewave::util {

void tuneAllocator(char** argv) {
#if defined(__GLIBC__) && defined(__linux__)
  if (std::getenv("SPLINEWAVE_ALLOCATOR_TUNED")) return;
  if (const char* preload = std::getenv("LD_PRELOAD"); preload && std::strstr(preload, "vgpreload")) return;
  std::string tunables;
  if (const char* existing = std::getenv("GLIBC_TUNABLES"); existing && *existing) tunables = std::string(existing) + ":";
  tunables += "glibc.malloc.hugetlb=1:glibc.malloc.top_pad=67108864"; // 64 MiB: see the header
  setenv("SPLINEWAVE_ALLOCATOR_TUNED", "1", 1);
  setenv("GLIBC_TUNABLES", tunables.c_str(), 1);
  execv("/proc/self/exe", argv);
  // exec failed (no /proc, say): continue with the default allocator.
#else
  (void)argv;
#endif
}

} // namespace splinewave::util
