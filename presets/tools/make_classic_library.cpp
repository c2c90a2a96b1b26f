// Writes one canonical preset per row of the classic OpenGL material table into a folder, and
// default.json (the built-in defaults, no view), through save_preset, so the files are exactly
// what the serializer writes. The table is
// classic-materials.tsv: tab-separated name, ambient rgb, diffuse rgb, specular rgb, shininess in
// [0, 1], after "#" comment lines and a header line. Maintainer tool; not built by default
// (presets/CMakeLists.txt).
//
//   phonglab_make_classic_library TABLE.tsv OUT_DIR
//
// Mapping (README "Preset format", "Built-in library"): ambient/diffuse/specular as published,
// emissive 0, shininess = published value * 128 (GL_SHININESS), and the reference lighting the
// table was tuned under: direction (0, 3, 3), s_d = s_s = 1 and s_a = 0.2 (the fixed-function
// global ambient 0.2 with light ambient 0: both only ever multiply m_a, so one s_a of 0.2 gives
// the same ambient term).
#include "presets/preset_io.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split_tabs(const std::string& line) {
    std::vector<std::string> fields;
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, '\t');) fields.push_back(field);
    return fields;
}

bool to_float(const std::string& text, float& out) {
    const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

bool to_double(const std::string& text, double& out) {
    const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
    return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: " << argv[0] << " TABLE.tsv OUT_DIR\n";
        return 2;
    }
    std::ifstream table(argv[1]);
    if (!table) {
        std::cerr << argv[1] << ": cannot open\n";
        return 1;
    }
    const std::filesystem::path out_dir = argv[2];
    int written = 0;
    bool header = true;
    for (std::string line; std::getline(table, line);) {
        if (line.empty() || line[0] == '#') continue;
        if (header) {  // the column names
            header = false;
            continue;
        }
        const std::vector<std::string> f = split_tabs(line);
        phonglab::Preset preset;
        preset.name = f.empty() ? "" : f[0];
        phonglab::Material& m = preset.scene.material;
        double published_shininess = 0.0;
        bool ok = f.size() == 11 && to_double(f[10], published_shininess);
        glm::vec3* colours[3] = {&m.ambient, &m.diffuse, &m.specular};
        for (int c = 0; ok && c < 3; ++c) {
            for (int i = 0; ok && i < 3; ++i) ok = to_float(f[static_cast<std::size_t>(1 + 3 * c + i)], (*colours[c])[i]);
        }
        if (!ok) {
            std::cerr << argv[1] << ": cannot read the row \"" << line << "\"\n";
            return 1;
        }
        m.emissive = glm::vec3(0.0f);
        m.shininess = static_cast<float>(published_shininess * 128.0);
        preset.scene.lights[0].direction = {0.0f, 3.0f, 3.0f};
        preset.scene.lights[0].ambient = glm::vec3(0.2f);
        preset.scene.lights[0].diffuse = glm::vec3(1.0f);
        preset.scene.lights[0].specular = glm::vec3(1.0f);
        preset.sections = {.light = true, .view = false};
        const std::filesystem::path path = out_dir / (phonglab::sanitize_file_name(preset.name) + ".json");
        if (const auto saved = phonglab::save_preset(path, preset); !saved.ok()) {
            std::cerr << saved.error().message << '\n';
            return 1;
        }
        std::cout << path.string() << '\n';
        ++written;
    }
    if (written == 0) {
        std::cerr << argv[1] << ": no materials in the table\n";
        return 1;
    }
    // default.json: the built-in defaults (scene.hpp), without a view, through the same serializer.
    phonglab::Preset defaults;
    defaults.name = "default";
    defaults.sections = {.light = true, .view = false};
    const std::filesystem::path default_path = out_dir / "default.json";
    if (const auto saved = phonglab::save_preset(default_path, defaults); !saved.ok()) {
        std::cerr << saved.error().message << '\n';
        return 1;
    }
    std::cout << default_path.string() << '\n';
    ++written;
    std::cerr << written << " presets written\n";
    return 0;
}
