// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Process-wide allocator settings for programs that transform large grids.
///
/// With glibc's defaults every transform pass gets fresh 4 KiB pages for its large temporaries
/// and pays a page fault per page on first touch; on the project machine that made the MRI's
/// `splinewave compress` 2.8× slower (5.5 s instead of 1.9 s) and wavelet decomposition 4–5×
/// slower (tests/bench/wavelet_bench). glibc's tunables fix it — transparent huge pages for the
/// heap (`glibc.malloc.hugetlb=1`) and a 1 GiB heap growth step (`glibc.malloc.top_pad`) — but
/// they are read only at process start (mallopt() equivalents freeze glibc's dynamic mmap
/// threshold and were measured to undo the gain). So tuneAllocator() sets GLIBC_TUNABLES and
/// re-executes the program once.

namespace splinewave::util {

/// On glibc/Linux: unless already done (SPLINEWAVE_ALLOCATOR_TUNED is set — set it yourself to
/// opt out) or running under valgrind, appends the tunables to GLIBC_TUNABLES and re-executes
/// /proc/self/exe with \p argv. Returns normally (untuned) if that is not possible. Call first
/// thing in main(), before threads or files are opened.
void tuneAllocator(char** argv);

} // namespace splinewave::util
