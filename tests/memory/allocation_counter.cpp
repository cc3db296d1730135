// SPDX-License-Identifier: AGPL-3.0-or-later
// The replaced global operator new / delete of splinewave_memory_tests (allocation_counter.hpp).
#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>

namespace {

std::atomic<std::size_t> g_live{0}, g_peak{0};

void* counted(void* p) {
  if (!p) throw std::bad_alloc();
  const std::size_t now = g_live.fetch_add(malloc_usable_size(p)) + malloc_usable_size(p);
  std::size_t peak = g_peak.load();
  while (now > peak && !g_peak.compare_exchange_weak(peak, now)) {
  }
  return p;
}

void release(void* p) noexcept {
  if (!p) return;
  g_live.fetch_sub(malloc_usable_size(p));
  std::free(p);
}

void* alignedAlloc(std::size_t n, std::align_val_t a) {
  const std::size_t al = std::size_t(a);
  return std::aligned_alloc(al, (n + al - 1) / al * al);
}

} // namespace

void* operator new(std::size_t n) { return counted(std::malloc(n ? n : 1)); }
void* operator new[](std::size_t n) { return counted(std::malloc(n ? n : 1)); }
void* operator new(std::size_t n, std::align_val_t a) { return counted(alignedAlloc(n ? n : 1, a)); }
void* operator new[](std::size_t n, std::align_val_t a) { return counted(alignedAlloc(n ? n : 1, a)); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }

namespace splinewave::testing {

std::size_t liveBytes() { return g_live.load(); }

void resetPeak() { g_peak.store(g_live.load()); }

std::size_t peakBytes() { return g_peak.load(); }

} // namespace splinewave::testing
