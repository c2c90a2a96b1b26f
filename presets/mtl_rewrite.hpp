// Writing edited materials back into the MTL file they came from, changing only what phonglab
// models: the editor's Save for an OBJ's own materials (README "Reading OBJ files").
#pragma once

#include "core/scene/scene.hpp"
#include "core/support/result.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace phonglab {

// What one material's write changed, for the status line and tests.
struct MtlRewrite {
    std::string text;                    // the whole new file
    std::vector<std::string> changed;    // "Kd of \"red\"" for each statement written or added
    std::vector<std::string> not_found;  // the names of `edited` the file does not define
};

// `text` (an MTL file as read, byte for byte) with each of `edited`'s materials, found by name
// (the first newmtl of that name, as parse_mtl reads them), holding its values. Only the Ka, Kd,
// Ks, Ke and Ns statements whose value differs from what the file gives (parse_mtl, `colours`
// as it read them) are written: the material's last such statement is rewritten in place (its
// indentation, keyword, trailing comment and line end kept), and one the material lacks is
// added after its last statement, indented and ended as that line is. Every other byte (other
// statements, comments, blank lines, order, the BOM, CRLF) is kept. A colour is written as three
// numbers, the shortest that read back as the same float (encoded back to sRGB when `colours`
// is Srgb). A name the file does not define is listed in `not_found`; the other fields of a
// Material (its texture) are not written. An error when the text does not parse (parse_mtl's).
Result<MtlRewrite> rewrite_mtl(std::string_view text, const std::string& file_label,
                               const std::vector<NamedMaterial>& edited, Encoding colours = Encoding::Linear);

}  // namespace phonglab
