// Small helpers the preset sources share. Internal to phonglab_presets.
#pragma once

#include "renderer/params.hpp"

#include <string>

namespace phonglab::detail {

// The JSON pointer of a parameter in a preset: its table key with '.' read as '/'
// ("material.shininess" -> "/material/shininess").
inline std::string param_pointer(const ParamSpec& spec) {
    std::string pointer = "/" + std::string(spec.key);
    for (char& c : pointer) {
        if (c == '.') c = '/';
    }
    return pointer;
}

// Parameters the model stores as float (the rest are double, tessellation int). Loading reads
// these with from_chars<float> from the token and saving prints the shortest decimal of the
// float, so that a saved value loads back as the same float.
inline bool stored_as_float(const ParamSpec& spec) {
    return spec.kind == ParamKind::Colour || spec.kind == ParamKind::Direction ||
           spec.id == ParamId::Shininess;
}

// "is a directory, not a regular file" and the like, for an st_mode that is not S_ISREG.
const char* not_regular_kind(unsigned mode);

// Whether `text` is valid UTF-8 (no overlong forms, no surrogates, nothing above U+10FFFF).
bool is_valid_utf8(std::string_view text);

}  // namespace phonglab::detail
