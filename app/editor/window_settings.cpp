#include "app/editor/window_settings.hpp"

#include "core/scene/params.hpp"
#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <system_error>
#include <tuple>

namespace phonglab {

WindowGeometry load_geometry(const std::filesystem::path& file) {
    WindowGeometry g;
    const Result<std::string> text = read_regular_file(file, std::uintmax_t{1} << 20, "window settings");
    if (!text) return g;
    try {
        const auto json = nlohmann::json::parse(*text);
        g.width = std::clamp(json.value("width", g.width), 320, 8192);
        g.height = std::clamp(json.value("height", g.height), 240, 8192);
        if (const auto l = json.find("layout"); l != json.end() && l->is_object()) {
            ui::LayoutSplits& s = g.layout;
            s = ui::sanitised({l->value("left", s.left), l->value("right", s.right), l->value("preview", s.preview),
                               l->value("light", s.light), l->value("view", s.view)});
        }
        if (const auto q = json.find("quality"); q != json.end() && q->is_object()) {
            Quality quality;
            if (!parse_frequency(q->value("shading", std::string("fragment")), quality.frequency) ||
                !parse_specular(q->value("specular", std::string("phong")), quality.specular)) {
                return g;
            }
            quality.auto_tessellation = q->value("auto_tessellation", false);
            quality.exact_sphere = q->value("exact_sphere", false);
            quality.exact_teapot = q->value("exact_teapot", false);
            quality.exact_torus = q->value("exact_torus", false);
            const int msaa = q->value("msaa", 1);
            quality.msaa = msaa == 4 || msaa == 8 ? msaa : 1;
            quality.float_target = q->value("float_target", false);
            g.quality = quality;
        }
    } catch (const nlohmann::json::exception&) {
        // A damaged settings file is not worth a word: the defaults do.
    }
    return g;
}

void save_geometry(const std::filesystem::path& file, const WindowGeometry& g) {
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    // A settings file that cannot be written costs only the remembered size: no message.
    const ui::LayoutSplits& l = g.layout;
    const auto fraction = [](float f) { return std::round(double(f) * 1000.0) / 1000.0; };  // 0.27, not 0.27000001
    nlohmann::json json{{"width", g.width},
                        {"height", g.height},
                        {"layout",
                         {{"left", fraction(l.left)},
                          {"right", fraction(l.right)},
                          {"preview", fraction(l.preview)},
                          {"light", fraction(l.light)},
                          {"view", fraction(l.view)}}}};
    if (g.quality) {
        json["quality"] = {{"shading", std::string(to_string(g.quality->frequency))},
                           {"specular", std::string(to_string(g.quality->specular))},
                           {"auto_tessellation", g.quality->auto_tessellation},
                           {"exact_sphere", g.quality->exact_sphere},
                           {"exact_teapot", g.quality->exact_teapot},
                           {"exact_torus", g.quality->exact_torus},
                           {"msaa", g.quality->msaa},
                           {"float_target", g.quality->float_target}};
    }
    (void)write_file_atomically(file, json.dump(2) + "\n");
}

bool parse_window_size(const std::string& text, WindowGeometry& g) {
    const auto size = parse_image_size(text, 240, kMaxImageSide);
    if (!size || size->first < 320) return false;
    std::tie(g.width, g.height) = *size;
    return true;
}

}  // namespace phonglab
