// libFuzzer target for the MTL importer: every input imports or gives an error naming the file;
// what imports is in range and survives export -> import unchanged.
#include "presets/preset_export.hpp"
#include "core/scene/params.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const auto result = phonglab::parse_mtl(text, "fuzz.mtl");
    if (const auto* error = std::get_if<phonglab::MtlError>(&result)) {
        if (error->message.rfind("fuzz.mtl", 0) != 0) std::abort();
        return 0;
    }
    for (const phonglab::MtlMaterial& m : std::get<phonglab::MtlImport>(result).materials) {
        phonglab::Scene scene;
        scene.material = m.material;
        if (phonglab::validate(scene)) std::abort();
        const auto back = phonglab::parse_mtl(phonglab::export_mtl(m.name, m.material).text, "back.mtl");
        const auto* ok = std::get_if<phonglab::MtlImport>(&back);
        if (!ok || ok->materials.size() != 1 || !(ok->materials[0].material == m.material)) std::abort();
    }
    return 0;
}
