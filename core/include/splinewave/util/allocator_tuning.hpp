// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Process-wide allocator settings for programs that transform large grids.
///
/// With glibc's defaults the heap is not backed by transparent huge pages (this machine's THP
/// mode is `madvise`), and the transform's strided passes over arrays of hundreds of MB pay a
/// TLB miss per 4 KiB page: `glibc.malloc.hugetlb=1` makes malloc madvise its memory, which made
/// the MRI's `splinewave compress` 2.8× faster and `decompress` of the 100× DEM 1.8× faster
/// (1.38 s → 0.77 s, 2026-12-18). The heap's growth step is 64 MiB
/// (`glibc.malloc.top_pad=67108864`): a constant, not a share of the data. The 1 GiB step used
/// before kept freed temporaries resident (decompress of the 100× DEM peaked at 268 MB against 213 MB
/// with 0); with 0, every large temporary freed and allocated again costs fresh pages — the greedy
/// terrain mesher of the sample DEM took 314 ms at ε = 1 m against 117 ms, decompress of the 100× DEM
/// 1.53 s against 0.80 s. 64 MiB keeps that speed for at most 64 MB more (the 100× DEM's decompress
/// 260 MB, still within 4× its float32 size; issue
/// 12: RSS is bounded by the input's size). Tunables are read only at process start, so
/// tuneAllocator() sets GLIBC_TUNABLES and re-executes the program once.

#include <cstddef>

namespace splinewave::util {

/// On glibc/Linux: unless already done (SPLINEWAVE_ALLOCATOR_TUNED is set — set it yourself to
/// opt out) or running under valgrind, appends the tunables to GLIBC_TUNABLES and re-executes
/// /proc/self/exe with \p argv. Returns normally (untuned) if that is not possible. Call first
/// thing in main(), before threads or files are opened.
void tuneAllocator(char** argv);

/// Returns the heap's free pages to the system (glibc: malloc_trim(0), which also releases free
/// pages inside the heap, not only at its top; elsewhere nothing). For a program about to hold
/// its largest arrays after a phase that left many small blocks freed — a GDAL read's block
/// cache, say — so they do not count in its resident size. Costs a walk of the free lists.
void releaseFreedMemory();

/// Gives the whole pages inside [data, data + bytes) back to the system (Linux: madvise
/// MADV_DONTNEED; elsewhere nothing): for an array read once front to back whose consumed part
/// is never read again. Those pages read as zero if touched later.
void discardPages(void* data, std::size_t bytes);

} // namespace splinewave::util
