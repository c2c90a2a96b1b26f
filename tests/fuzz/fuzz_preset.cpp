// libFuzzer target for the preset loader: every input either loads or gives an error, never a
// crash or a hang; what loads is in range and survives save -> load unchanged.
#include "presets/preset_io.hpp"
#include "core/scene/params.hpp"

#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const phonglab::PresetResult result = phonglab::parse_preset(text, "fuzz.json");
    if (!result.ok()) {
        if (result.error().message.rfind("fuzz.json", 0) != 0) std::abort();  // errors name the file
        return 0;
    }
    const phonglab::Preset& preset = result.value();
    if (!phonglab::validate(preset.scene).ok()) std::abort();  // loaded values are in range
    const auto saved = phonglab::serialize_preset(preset);
    if (saved.ok()) {
        const phonglab::PresetResult again = phonglab::parse_preset(saved.value(), "again.json");
        if (!again.ok() || !(again->scene == preset.scene)) std::abort();  // round trip
    }
    return 0;
}
