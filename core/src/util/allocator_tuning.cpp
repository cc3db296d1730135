// SPDX-License-Identifier: AGPL-3.0-or-later
// glibc malloc tunables for large transient grid buffers, applied by one re-exec (see
// allocator_tuning.hpp for the measurements).
#include "splinewave/util/allocator_tuning.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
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

void releaseFreedMemory() {
#if defined(__GLIBC__) && defined(__linux__)
  malloc_trim(0);
#endif
}

void discardPages(void* data, std::size_t bytes) {
#if defined(__linux__)
  const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_DONTNEED);
#else
  (void)data;
  (void)bytes;
#endif
}

} // namespace splinewave::util
