// SPDX-License-Identifier: AGPL-3.0-or-later
#pragma once
/// \file
/// Process-wide allocator setting for programs that transform large grids.
///
/// With glibc's defaults every transform pass gets fresh pages for its large temporaries and
/// pays a page fault per 4 KiB on first touch; on the project machine that made cubic 2-D
/// decomposition 4–5× slower (30–48 MB/s instead of 150–206 MB/s per core, measured with
/// tests/bench/wavelet_bench). Growing the heap in large steps keeps freed memory for reuse.
/// Executables call tuneAllocator() once at start-up. (Other mallopt settings, e.g. a fixed mmap
/// threshold, freeze glibc's dynamic thresholds and undo the gain — measured.)

namespace splinewave::util {

/// Sets glibc's M_TOP_PAD to 1 GiB (address space only; untouched pages cost nothing); no-op on
/// other C libraries.
void tuneAllocator();

} // namespace splinewave::util
