#include "app/render_command.hpp"

#include "presets/preset_io.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/headless/headless_context.hpp"
#include "renderer/mesh_obj.hpp"
#include "renderer/params.hpp"
#include "renderer/png_io.hpp"

#include <CLI/CLI.hpp>

#include <charconv>
#include <filesystem>
#include <iostream>

namespace phonglab {
namespace {

constexpr int kMaxImageSide = 8192;

struct UsageError {
    std::string message;
};

void parse_size(const std::string& text, int& width, int& height) {
    const auto x = text.find('x');
    const auto number = [&](std::string_view part, int& out) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
        return ec == std::errc{} && end == part.data() + part.size() && !part.empty();
    };
    if (x == std::string::npos || !number(std::string_view(text).substr(0, x), width) ||
        !number(std::string_view(text).substr(x + 1), height)) {
        throw UsageError{"--size: expected WIDTHxHEIGHT such as 512x512, got \"" + text + "\""};
    }
    if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
        throw UsageError{"--size: each side must be in [1, " + std::to_string(kMaxImageSide) +
                         "], got \"" + text + "\""};
    }
}

Scene build_scene(const RenderOptions& options) {
    Scene scene;
    if (!options.preset.empty()) {
        PresetResult result = load_preset(options.preset);
        if (auto* error = std::get_if<PresetError>(&result)) throw UsageError{error->message};
        Preset& preset = std::get<Preset>(result);
        for (const std::string& warning : preset.warnings) std::cerr << "phonglab: warning: " << warning << '\n';
        scene = preset.scene;
    }
    if (options.shape && !parse_shape(*options.shape, scene.shape)) {
        throw UsageError{"--shape: must be one of " + shape_names(false) + ", got \"" + *options.shape + "\""};
    }
    if (options.tessellation) {
        const ParamSpec& spec = param_spec(ParamId::Tessellation);
        if (auto problem = check_scalar(spec, *options.tessellation)) {
            throw UsageError{"--tessellation: " + *problem};
        }
        scene.tessellation = *options.tessellation;
    }
    if (options.tone_map && !parse_tone_map(*options.tone_map, scene.output.tone_map)) {
        throw UsageError{"--tone-map: must be clamp or reinhard, got \"" + *options.tone_map + "\""};
    }
    if (options.encoding && !parse_encoding(*options.encoding, scene.output.encoding)) {
        throw UsageError{"--encoding: must be linear or srgb, got \"" + *options.encoding + "\""};
    }
    if (auto problem = validate(scene)) throw UsageError{*problem};
    return scene;
}

void check_output_path(const std::string& output) {
    namespace fs = std::filesystem;
    if (output.empty()) throw UsageError{"-o: the output file name is empty"};
    const fs::path path(output);
    std::error_code ec;
    if (fs::is_directory(path, ec)) throw UsageError{"-o " + output + ": is a directory"};
    const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec)) {
        throw UsageError{"-o " + output + ": the folder " + parent.string() + " does not exist"};
    }
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderOptions& options) {
    CLI::App* render = app.add_subcommand(
        "render", "Render a preset (or the built-in defaults) headless to a PNG file");
    render->add_option("preset", options.preset, "Preset file (.json); omit for the defaults");
    render->add_option("-o,--output", options.output, "PNG file to write")->required();
    render->add_option("--size", options.size, "Image size as WIDTHxHEIGHT")->capture_default_str();
    render->add_option("--shape", options.shape, "Preview shape: " + shape_names(false));
    render->add_option("--tessellation", options.tessellation,
                       "Subdivision level 0-7 of the shape (default 4)");
    render->add_option("--tone-map", options.tone_map,
                       "What happens above 1: clamp (default) or reinhard (c/(1+c))");
    render->add_option("--obj", options.obj,
                       "Draw the mesh of this Wavefront OBJ file (centred, scaled into the unit "
                       "sphere) instead of the shape");
    render->add_option("--encoding", options.encoding,
                       "Pixel encoding: linear (default, as fixed-function GL) or srgb");
    return render;
}

int run_render(const RenderOptions& options) {
    Scene scene;
    int width = 0, height = 0;
    try {
        parse_size(options.size, width, height);
        scene = build_scene(options);
        check_output_path(options.output);
    } catch (const UsageError& error) {
        std::cerr << "phonglab render: " << error.message << '\n';
        return 2;
    }

    std::optional<CustomMesh> custom;
    if (!options.obj.empty()) {
        ObjLoadResult obj = load_obj(options.obj);
        for (const std::string& warning : obj.warnings) std::cerr << "phonglab render: warning: " << warning << '\n';
        if (!obj.mesh) {
            std::cerr << "phonglab render: --obj: " << obj.error << '\n';
            return 2;
        }
        custom = CustomMesh{options.obj, std::move(*obj.mesh)};
    }

    Image image;
    try {
        HeadlessGl gl = create_headless_context();
        gl::PhongRenderer renderer;
        image = renderer.render_image(scene, width, height, custom ? &*custom : nullptr);
    } catch (const gl::GlError& error) {
        std::cerr << "phonglab render: " << error.what() << '\n';
        return 1;
    }
    try {
        write_png(options.output, image);
    } catch (const PngError& error) {
        std::cerr << "phonglab render: " << error.what() << '\n';
        return 2;
    }
    std::cout << options.output << '\n';
    return 0;
}

}  // namespace phonglab
