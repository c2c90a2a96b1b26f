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
    if (!result.ok()) {
        if (result.error().message.rfind("fuzz.mtl", 0) != 0) std::abort();
        return 0;
    }
    for (const phonglab::MtlMaterial& m : result.value().materials) {
        phonglab::Scene scene;
        scene.material = m.material;
        if (!phonglab::validate(scene).ok()) std::abort();
        const auto back = phonglab::parse_mtl(phonglab::export_mtl(m.name, m.material).text, "back.mtl");
        if (!back.ok() || back->materials.size() != 1 || !(back->materials[0].material == m.material)) std::abort();
    }
    return 0;
}
