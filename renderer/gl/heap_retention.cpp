#include "renderer/gl/heap_retention.hpp"

#include <cstdlib>
#include <cstring>
#include <mutex>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace phonglab::gl {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitizerAllocator = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || __has_feature(thread_sanitizer)
constexpr bool kSanitizerAllocator = true;
#else
constexpr bool kSanitizerAllocator = false;
#endif
#else
constexpr bool kSanitizerAllocator = false;
#endif

// Whether the user has chosen malloc's settings through glibc's environment.
bool user_set_malloc_tunables() {
    if (std::getenv("MALLOC_TRIM_THRESHOLD_") || std::getenv("MALLOC_MMAP_THRESHOLD_") ||
        std::getenv("MALLOC_TOP_PAD_"))
        return true;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    return tunables && std::strstr(tunables, "glibc.malloc.") != nullptr;
}

}  // namespace

bool is_software_rasteriser(std::string_view gl_renderer) {
    return gl_renderer.find("llvmpipe") != std::string_view::npos ||
           gl_renderer.find("softpipe") != std::string_view::npos;
}

bool heap_retention_possible() {
#if defined(__GLIBC__)
    return !kSanitizerAllocator && !user_set_malloc_tunables();
#else
    return false;
#endif
}

bool retain_freed_heap_for(std::string_view gl_renderer) {
    if (!is_software_rasteriser(gl_renderer)) return false;
    static std::once_flag once;
    bool done = false;
    std::call_once(once, [&] {
        if (!heap_retention_possible()) return;
#if defined(__GLIBC__)
        done = mallopt(M_TRIM_THRESHOLD, static_cast<int>(kTrimThreshold)) == 1 &&
               mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMmapThreshold)) == 1;
#endif
    });
    return done;
}

}  // namespace phonglab::gl
