// SPDX-License-Identifier: AGPL-3.0-or-later
// glibc heap growth step for large transient grid buffers (see allocator_tuning.hpp).
#include "splinewave/util/allocator_tuning.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace splinewave::util {

void tuneAllocator() {
#if defined(__GLIBC__)
  mallopt(M_TOP_PAD, 1 << 30);
#endif
}

} // namespace splinewave::util
