#include "app/sanitizer_support.hpp"

#if defined(PHONGLAB_SANITIZE)
#include <dlfcn.h>
#include <link.h>

#include <cstring>
#endif

namespace phonglab {

void keep_gl_drivers_loaded_for_leak_reports() {
#if defined(PHONGLAB_SANITIZE)
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            const char* name = info->dlpi_name;
            const std::size_t length = name ? std::strlen(name) : 0;
            constexpr const char kSuffix[] = "_dri.so";
            constexpr std::size_t kSuffixLength = sizeof(kSuffix) - 1;
            if (length > kSuffixLength && std::strcmp(name + length - kSuffixLength, kSuffix) == 0) {
                // RTLD_NOLOAD: only an object already loaded; RTLD_NODELETE: never unloaded, even
                // after every dlclose. The handle is dropped on purpose: it pins nothing more.
                dlopen(name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
            }
            return 0;
        },
        nullptr);
#endif
}

}  // namespace phonglab
