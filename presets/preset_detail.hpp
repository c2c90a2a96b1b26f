// Small helpers the preset sources share. Internal to phonglab_presets.
#pragma once

#include "core/scene/params.hpp"
#include "core/support/result.hpp"
#include "core/support/utf8.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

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

// A file's name as messages show it: control bytes and invalid UTF-8 escaped (a file name can
// hold ESC), cut only past kMaxLabelBytes.
inline constexpr std::size_t kMaxLabelBytes = 4096;
inline std::string message_label(std::string_view path) { return printable_field(path, kMaxLabelBytes); }

// The encoding of a text that is UTF-16 or UTF-32 rather than UTF-8, or nothing. By its byte
// order mark, else by the zero bytes of its first character, which in a preset or an MTL file is
// ASCII (as RFC 4627 section 3 tells JSON's encodings apart): 00 00 00 xx is UTF-32BE,
// xx 00 00 00 UTF-32LE, 00 xx UTF-16BE, xx 00 UTF-16LE.
inline std::optional<std::string_view> wide_encoding(std::string_view text) {
    using namespace std::string_view_literals;
    const auto starts = [&](std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; };
    if (starts("\x00\x00\xFE\xFF"sv)) return "UTF-32BE"sv;
    if (starts("\xFF\xFE\x00\x00"sv)) return "UTF-32LE"sv;
    if (starts("\xFE\xFF"sv)) return "UTF-16BE"sv;
    if (starts("\xFF\xFE"sv)) return "UTF-16LE"sv;
    const auto zero = [&](std::size_t i) { return text[i] == '\0'; };
    if (text.size() >= 4 && zero(0) && zero(1) && zero(2) && !zero(3)) return "UTF-32BE"sv;
    if (text.size() >= 4 && !zero(0) && zero(1) && zero(2) && zero(3)) return "UTF-32LE"sv;
    if (text.size() >= 2 && zero(0) && !zero(1)) return "UTF-16BE"sv;
    if (text.size() >= 2 && !zero(0) && zero(1)) return "UTF-16LE"sv;
    return std::nullopt;
}

// A file's text as the readers take it: not UTF-16 or UTF-32 ("<file>: the file is UTF-16LE;
// <kind> must be UTF-8"), no NUL byte ("<file>:<line>:<column>: a NUL byte; <kind> must be UTF-8
// text without NUL bytes"). `kind` names the files: "presets", "MTL files".
Status check_text_encoding(std::string_view text, const std::string& file_label, std::string_view kind);

}  // namespace phonglab::detail
