// What a software rasteriser's frames cost the C library's allocator, and the setting that
// keeps them from paying it every frame.
#pragma once

#include <string_view>

namespace phonglab::gl {

// Whether GL_RENDERER names one of Mesa's software rasterisers (llvmpipe, softpipe): where every
// fragment runs on the CPU, and where the renderer carries the lights' values in flat varyings.
bool is_software_rasteriser(std::string_view gl_renderer);

// llvmpipe (Mesa 22.3) bins each frame's triangles into 64 KiB blocks it mallocs, with every
// fragment input's plane equations per triangle (flat varyings too), and frees all but the first
// when the frame is done: the bench's eight lights at 1024x1024, 125 flat components, are about
// 8.6 MiB a frame. glibc gives the freed top of its heap back to the kernel once it passes the
// trim threshold (128 KiB, or a bigger one it moves to after freeing large blocks), so the next
// frame faults every page in again: about 2000 page faults, 4-16 ms a frame on this machine's
// virtual machine, or 28-40 ms a frame where 24 ms is the program's own cost, depending on what
// the process had allocated and freed before (a program built before the eight-light one moved
// the threshold; so did the order the bench built its programs in).
//
// So on a software rasteriser this asks glibc (mallopt) to keep up to kTrimThreshold of free
// memory at the top of its heap and to serve blocks below kMmapThreshold from the heap rather
// than from mappings of their own (which would be unmapped at each free, a read-back of a
// 1024x1024 picture's 4 MiB too). It is done once a process, on the first call that names a
// software rasteriser, and not at all where the user has set glibc's malloc tunables
// (MALLOC_TRIM_THRESHOLD_, MALLOC_MMAP_THRESHOLD_, GLIBC_TUNABLES with a malloc setting) or
// where glibc's allocator is not the one in use (a sanitizer's). Returns whether it did so now.
bool retain_freed_heap_for(std::string_view gl_renderer);

// Whether retain_freed_heap_for can set anything in this process: glibc's allocator is the one in
// use (no sanitizer's) and the user has set none of its malloc tunables.
bool heap_retention_possible();

inline constexpr long kTrimThreshold = 64L << 20;  // 64 MiB
inline constexpr long kMmapThreshold = 32L << 20;  // glibc's own most on 64-bit systems

}  // namespace phonglab::gl
