// How much memory this process holds, for the soak tests and the editor's `memory` script verb.
#pragma once

namespace phonglab {

// Resident set size, KiB (Linux: /proc/self/status, VmRSS); -1 if unknown.
long resident_kib();

// Bytes malloc has handed out and not had back (all arenas, mmapped blocks included), KiB
// (glibc's mallinfo2). 0 under AddressSanitizer, whose allocator glibc does not see.
long malloc_in_use_kib();

}  // namespace phonglab
