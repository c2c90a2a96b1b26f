#include "app/cli/render_command.hpp"
#include "app/cli/preset_names.hpp"
#include "app/cli/usage_error.hpp"

#include "app/fault_injection.hpp"
#include "presets/obj_materials.hpp"
#include "presets/preset_io.hpp"
#include "presets/shot_metadata.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "core/support/atomic_file.hpp"
#include "core/support/file_read.hpp"
#include "renderer/headless/headless_context.hpp"
#include "core/imaging/image_file.hpp"
#include "core/geometry/mesh_obj.hpp"
#include "core/scene/params.hpp"
#include "core/imaging/png_io.hpp"
#include "core/support/utf8.hpp"
#include "app/cli/backend_flags.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <variant>

#include <unistd.h>

namespace phonglab {
namespace {

namespace fs = std::filesystem;
constexpr const char* kDefaultSize = "512x512";

// A path as a message shows it: control bytes and invalid UTF-8 escaped, very long ones cut.
std::string shown(const fs::path& path) { return printable_field(path.string(), 1024); }

void parse_size(const std::string& text, int& width, int& height) {
    const auto size = parse_image_size(text);
    if (!size) {
        throw UsageError{"--size: expected WIDTHxHEIGHT with each side in [1, " + std::to_string(kMaxImageSide) +
                         "], such as 512x512, got \"" + text + "\""};
    }
    std::tie(width, height) = *size;
}

// The options that override what a file says, checked once before anything is rendered.
struct Overrides {
    std::optional<Shape> shape;
    std::optional<int> tessellation;
    std::optional<ToneMap> tone_map;
    std::optional<Encoding> encoding;
    std::optional<std::pair<int, int>> size;
    std::optional<ShadingFrequency> shading;
    std::optional<SpecularModel> specular;
    std::optional<fs::path> texture;
    std::optional<double> max_error;
    std::optional<double> max_edge_error;
};

Overrides check_overrides(const RenderOptions& options) {
    Overrides o;
    if (options.max_error) {
        const Status budget = check_scalar(param_spec(ParamId::MaxError), *options.max_error);
        if (!budget.ok()) throw UsageError{"--max-error: " + budget.error().message};
        o.max_error = *options.max_error;
    }
    if (options.max_edge_error) {
        const Status budget = check_scalar(param_spec(ParamId::MaxEdgeError), *options.max_edge_error);
        if (!budget.ok()) throw UsageError{"--max-edge-error: " + budget.error().message};
        o.max_edge_error = *options.max_edge_error;
    }
    if (options.size) {
        int w = 0, h = 0;
        parse_size(*options.size, w, h);
        o.size = std::pair{w, h};
    }
    if (options.shape) {
        Shape s{};
        if (!parse_shape(*options.shape, s)) {
            throw UsageError{"--shape: must be one of " + shape_names(false) + ", got \"" + *options.shape + "\""};
        }
        o.shape = s;
    }
    if (options.tessellation) {
        const Status level = check_scalar(param_spec(ParamId::Tessellation), *options.tessellation);
        if (!level.ok()) throw UsageError{"--tessellation: " + level.error().message};
        o.tessellation = *options.tessellation;
    }
    if (options.tone_map) {
        ToneMap t{};
        if (!parse_tone_map(*options.tone_map, t)) {
            throw UsageError{"--tone-map: must be clamp or reinhard, got \"" + *options.tone_map + "\""};
        }
        o.tone_map = t;
    }
    if (options.encoding) {
        Encoding e{};
        if (!parse_encoding(*options.encoding, e)) {
            throw UsageError{"--encoding: must be linear or srgb, got \"" + *options.encoding + "\""};
        }
        o.encoding = e;
    }
    if (options.shading) {
        ShadingFrequency f{};
        if (!parse_frequency(*options.shading, f)) {
            throw UsageError{"--shading: must be flat, vertex or fragment, got \"" + *options.shading + "\""};
        }
        o.shading = f;
    }
    if (options.specular) {
        SpecularModel m{};
        if (!parse_specular(*options.specular, m)) {
            throw UsageError{"--specular: must be phong or blinn, got \"" + *options.specular + "\""};
        }
        o.specular = m;
    }
    if (options.texture) {
        if (options.texture->empty()) throw UsageError{"--texture: the file name is empty"};
        o.texture = fs::path(*options.texture);
    }
    return o;
}

// One picture to make: where its scene comes from and where it goes.
struct Job {
    fs::path input;  // empty: the built-in defaults
    fs::path output;
};

struct Prepared {
    std::string name;
    Scene scene;
    int width = 0, height = 0;
    // The OBJ to draw (empty: the shape), as an absolute path: a screenshot records it so, and
    // renders again from any folder. `obj_origin` names where it came from, for messages
    // ("--obj", or "<shot.png>: phonglab.render: obj").
    std::string obj;
    std::string obj_origin;
    // The diffuse texture to load (empty: none), and what to call it in a message about it
    // ("--texture", or "<preset>: /material/diffuse_texture").
    fs::path texture;
    std::string texture_origin;
};

Prepared prepare(const Job& job, const Overrides& o, const RenderOptions& options) {
    Prepared p;
    ShotSettings shot;
    if (!job.input.empty()) {
        const PresetResult result = load_scene_file(job.input, Scene{}, &shot);
        if (!result.ok()) throw UsageError{result.error().message};
        const Preset& preset = result.value();
        for (const std::string& warning : preset.warnings) std::cerr << "phonglab render: warning: " << warning << '\n';
        p.scene = preset.scene;
        p.name = preset.name.empty() ? job.input.stem().string() : preset.name;
    } else {
        p.name = "default";
    }
    if (o.shape) p.scene.shape = *o.shape;
    if (o.tessellation) p.scene.tessellation = *o.tessellation;
    if (o.tone_map) p.scene.output.tone_map = *o.tone_map;
    if (o.encoding) p.scene.output.encoding = *o.encoding;
    if (o.shading) p.scene.quality.frequency = *o.shading;
    if (o.specular) p.scene.quality.specular = *o.specular;
    if (options.auto_tessellation) p.scene.quality.auto_tessellation = true;
    if (options.exact_sphere) p.scene.quality.exact_sphere = true;
    if (options.exact_teapot) p.scene.quality.exact_teapot = true;
    if (options.exact_torus) p.scene.quality.exact_torus = true;
    if (options.msaa) p.scene.quality.msaa = *options.msaa;
    if (options.float_target) p.scene.quality.float_target = true;
    if (o.max_error) p.scene.quality.max_error = *o.max_error;
    if (o.max_edge_error) p.scene.quality.max_edge_error = *o.max_edge_error;
    // The texture: --texture (relative to the working folder), else the preset's (relative to
    // the preset's folder). The picture's metadata records it as an absolute path, so that the
    // PNG renders again from anywhere.
    Material& material = p.scene.material;
    if (o.texture) {
        p.texture = *o.texture;
        p.texture_origin = "--texture";
    } else if (!material.diffuse_texture.empty()) {
        p.texture = resolve_texture_path(job.input, material.diffuse_texture);
        p.texture_origin = shown(job.input) + ": /material/diffuse_texture";
    }
    if (options.texture_ambient) material.texture_ambient = true;
    if (!p.texture.empty()) {
        std::error_code ec;
        const fs::path absolute = fs::absolute(p.texture, ec);
        material.diffuse_texture = (ec ? p.texture : absolute).lexically_normal().string();
        Preset probe;
        probe.scene = p.scene;
        const auto serialized = serialize_preset(probe);
        if (!serialized.ok()) {
            throw UsageError{p.texture_origin + ": " + shown(p.texture) + ": " +
                             serialized.error().message};
        }
    } else {
        material.diffuse_texture.clear();
        material.texture_ambient = false;  // means nothing without a texture
    }
    if (const Status valid = validate(p.scene); !valid.ok()) {
        throw UsageError{(job.input.empty() ? std::string("defaults") : shown(job.input)) + ": " +
                         valid.error().message};
    }
    if (o.size) {
        std::tie(p.width, p.height) = *o.size;
    } else if (shot.width > 0 && shot.height > 0 && shot.width <= kMaxImageSide && shot.height <= kMaxImageSide) {
        p.width = shot.width;
        p.height = shot.height;
    } else {
        parse_size(kDefaultSize, p.width, p.height);
    }
    // The OBJ: --obj (relative to the working folder), else the screenshot's (recorded absolute;
    // a relative one, from a screenshot of an older phonglab, relative to the screenshot's folder).
    fs::path obj;
    if (!options.obj.empty()) {
        obj = options.obj;
        p.obj_origin = "--obj";
    } else if (!shot.obj.empty()) {
        obj = fs::path(shot.obj).is_absolute() ? fs::path(shot.obj) : job.input.parent_path() / shot.obj;
        p.obj_origin = shown(job.input) + ": phonglab.render: obj";
    }
    if (!obj.empty()) {
        std::error_code ec;
        const fs::path absolute = fs::absolute(obj, ec);
        p.obj = (ec ? obj : absolute).lexically_normal().string();
    }
    return p;
}

void check_output_file(const fs::path& path) {
    std::error_code ec;
    if (path.empty()) throw UsageError{"-o: the output file name is empty"};
    if (fs::is_directory(path, ec)) throw UsageError{"-o " + shown(path) + ": is a directory"};
    const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
    if (!fs::is_directory(parent, ec)) {
        throw UsageError{"-o " + shown(path) + ": the folder " + shown(parent) + " does not exist"};
    }
}

// Expands folders to the presets and PNGs directly in them, sorted.
std::vector<fs::path> expand_inputs(const std::vector<std::string>& inputs) {
    std::vector<fs::path> files;
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (!fs::is_directory(input, ec)) {
            files.emplace_back(input);
            continue;
        }
        std::vector<fs::path> found;
        for (const auto& entry : fs::directory_iterator(input, ec)) {
            const std::string ext = entry.path().extension().string();
            // Hidden files are skipped, as the preset library skips them: so is a stale temporary
            // file of an interrupted write (".NAME.tmp-PID-N").
            const std::string file_name = entry.path().filename().string();
            if (file_name.starts_with(".") || is_atomic_temp_name(file_name)) continue;
            if (entry.is_regular_file(ec) && (ext == ".json" || ext == ".png")) found.push_back(entry.path());
        }
        std::sort(found.begin(), found.end());
        files.insert(files.end(), found.begin(), found.end());
    }
    return files;
}

// Each input as a path: a preset's name (`phonglab presets`) becomes its file.
std::vector<std::string> resolve_inputs(const std::vector<std::string>& inputs) {
    std::vector<std::string> paths;
    for (const std::string& input : inputs) {
        const Result<fs::path> path = resolve_preset(input);
        if (!path.ok()) throw UsageError{path.error().message};
        paths.push_back(path.value().string());
    }
    return paths;
}

std::vector<Job> plan(const RenderOptions& options) {
    const std::vector<std::string> given = resolve_inputs(options.inputs);
    const std::vector<fs::path> inputs = expand_inputs(given);
    std::error_code ec;
    const bool folder_input = std::any_of(given.begin(), given.end(),
                                          [&](const std::string& i) { return fs::is_directory(i, ec); });
    if (inputs.size() <= 1 && !folder_input) {
        check_output_file(options.output);
        if (replaced_input(options.output, inputs)) {
            throw UsageError{"-o " + shown(options.output) + ": is the input itself; write the picture elsewhere"};
        }
        return {Job{inputs.empty() ? fs::path() : inputs.front(), options.output}};
    }
    if (!fs::is_directory(options.output, ec)) {
        std::string why = std::to_string(given.size()) + " inputs";
        for (const std::string& i : given) {
            if (fs::is_directory(i, ec)) why = shown(i) + " is a folder";
        }
        throw UsageError{"-o " + shown(options.output) + ": " + why + ", so -o must be an existing folder"};
    }
    // Every output name is decided before anything is written: names that clash (two inputs
    // called gold, or gold and gold-2) get the next free -N, and no output replaces an input.
    std::set<fs::path> taken;
    for (const fs::path& input : inputs) taken.insert(fs::weakly_canonical(input, ec));
    std::vector<Job> jobs;
    for (const fs::path& input : inputs) {
        const std::string stem = input.stem().string();
        fs::path output = fs::path(options.output) / (stem + ".png");
        for (int n = 2; taken.count(fs::weakly_canonical(output, ec)) || replaced_input(output, inputs); ++n) {
            output = fs::path(options.output) / (stem + "-" + std::to_string(n) + ".png");
        }
        taken.insert(fs::weakly_canonical(output, ec));
        jobs.push_back(Job{input, output});
    }
    return jobs;
}

class Progress {
public:
    explicit Progress(std::size_t total) : total_(total), tty_(::isatty(STDERR_FILENO) == 1) {}
    void step(std::size_t index, const fs::path& input) const {
        if (total_ <= 1) return;
        const std::string name = shown(input.filename());
        if (tty_) {
            constexpr int kWidth = 30;
            const int filled = int((index + 1) * kWidth / total_);
            std::cerr << "\r[" << std::string(std::size_t(filled), '#') << std::string(std::size_t(kWidth - filled), '.')
                      << "] " << index + 1 << "/" << total_ << " " << name << "\033[K" << std::flush;
        } else {
            std::cerr << "phonglab render: " << index + 1 << "/" << total_ << " " << name << '\n';
        }
    }
    void done() const {
        if (tty_ && total_ > 1) std::cerr << '\n';
    }

private:
    std::size_t total_;
    bool tty_;
};

// Loads the OBJ of a picture, showing how far a big file has got.
ObjLoadResult load_obj_showing_progress(const std::string& path) {
    // How far a big file has got: on a terminal a line rewritten in place; off
    // one (a pipe, CI), as batch progress does, plain lines, one at each tenth,
    // for files of 1 MiB or more (smaller ones load in a moment).
    ObjProgress report;
    const std::string name = shown(fs::path(path).filename());
    int last_percent = -1;
    bool rewritten = false;
    if (::isatty(STDERR_FILENO) == 1) {
        rewritten = true;
        report = [&](double fraction) {
            const int percent = int(100.0 * fraction);
            if (percent != last_percent) {
                last_percent = percent;
                std::cerr << "\rloading " << name << ": " << percent << "%\033[K" << std::flush;
            }
            return true;
        };
    } else {
        constexpr std::uintmax_t kProgressLinesFrom = std::uintmax_t{1} << 20U;
        std::error_code size_error;
        const std::uintmax_t bytes = fs::file_size(path, size_error);
        if (!size_error && bytes >= kProgressLinesFrom) {
            report = [&](double fraction) {
                const int percent = 10 * int(10.0 * fraction);
                if (percent > last_percent && percent > 0) {
                    last_percent = percent;
                    std::cerr << "phonglab render: loading " << name << ": " << percent << "%\n";
                }
                return true;
            };
        }
    }
    ObjLoadResult obj = load_obj(path, true, kMaxObjTriangles, report);
    if (rewritten && last_percent >= 0) std::cerr << "\r\033[K" << std::flush;
    return obj;
}

// An OBJ as a picture draws it: the mesh and the materials its groups name.
struct ObjScene {
    CustomMesh mesh;
    std::vector<NamedMaterial> materials;
    std::map<std::string, Image> textures;  // the materials' map_Kd images that could be read, by path
    std::vector<fs::path> libraries;        // the MTL files read

    std::map<std::string, const Image*> texture_images() const {
        std::map<std::string, const Image*> images;
        for (const auto& [path, image] : textures) images.emplace(path, &image);
        return images;
    }
};

std::vector<fs::path> library_paths(const std::vector<MaterialLibrary>& libraries) {
    std::vector<fs::path> paths;
    for (const MaterialLibrary& library : libraries) paths.push_back(library.path);
    return paths;
}


// What the pictures of one run share: the OBJ meshes loaded, the last texture loaded (a batch of
// presets sharing one loads it once), and the GL context and renderer, made for the first
// picture that gets as far as drawing.
// `--timings`: milliseconds of each step of one picture (context and renderer: the first only).
struct StepTimes {
    double scene = 0, context = 0, renderer = 0, png = 0;
    gl::PhongRenderer::ImageTimings image;
};

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

struct RenderSession {
    Clock::time_point start = Clock::now();
    StepTimes times;  // of the picture being made
    std::optional<HeadlessGl> gl;
    std::optional<gl::PhongRenderer> renderer;
    std::map<std::string, ObjScene> meshes;
    std::string texture_key;
    std::optional<Image> texture;
};

// Thrown when no GL context can be made: no picture can be drawn at all.
struct NoContext {
    std::string message;
};

// The OBJ a picture draws instead of the shape, with its own materials (loaded once a run), or
// nullptr.
const ObjScene* mesh_for(RenderSession& session, const Prepared& p) {
    if (p.obj.empty()) return nullptr;
    auto it = session.meshes.find(p.obj);
    if (it == session.meshes.end()) {
        ObjLoadResult obj = load_obj_showing_progress(p.obj);
        const auto warn = [](const std::vector<std::string>& warnings) {
            for (const std::string& w : warnings) std::cerr << "phonglab render: warning: " << w << '\n';
        };
        warn(obj.warnings);
        if (!obj.mesh.ok()) throw UsageError{p.obj_origin + ": " + obj.mesh.error().message};
        ObjMaterials materials = read_obj_materials(p.obj, *obj.mesh, obj.libraries);
        std::map<std::string, Image> textures = load_material_textures(p.obj, materials.materials, materials.warnings);
        warn(materials.warnings);
        it = session.meshes
                 .emplace(p.obj, ObjScene{make_custom_mesh(p.obj, std::move(obj.mesh).value()), std::move(materials.materials),
                                          std::move(textures), library_paths(obj.libraries)})
                 .first;
    }
    return &it->second;
}

// Loads the picture's texture, unless it is the one loaded last.
void load_texture(RenderSession& session, const Prepared& p) {
    const std::string key = p.texture.string();
    if (!p.texture.empty() && (!session.texture || session.texture_key != key)) {
        Result<Image> loaded = load_image_file(p.texture);
        if (!loaded) throw UsageError{p.texture_origin + ": " + loaded.error().message};
        session.texture = std::move(loaded).value();
        session.texture_key = key;
    }
}

// The context and the renderer, made once, for the first picture drawn.
void start_gl(RenderSession& session, const RenderOptions& options) {
    if (session.gl) return;
    Clock::time_point start = Clock::now();
    try {
        session.gl = create_headless_context();
    } catch (const gl::GlError& error) {
        throw NoContext{error.what()};
    }
    session.times.context = ms_since(start);
    if (options.verbose) {
        std::cerr << "phonglab render: backend " << session.gl->backend << ": " << session.gl->info.renderer << ", "
                  << session.gl->info.version << '\n';
    }
    start = Clock::now();
    // Only the programs the pictures need (the first picture's, at its first draw).
    session.renderer.emplace(gl::PhongRenderer::Prebuild::Nothing);
    inject_faults_from_environment(*session.renderer);
    session.renderer->set_shader_mode(options.generic_shader ? ShaderMode::Generic
                                                             : ShaderMode::Specialised);
    session.times.renderer = ms_since(start);
}

// --timings' line for one picture.
void print_timings(const RenderSession& session, const fs::path& output) {
    const StepTimes& t = session.times;
    char line[512];
    std::snprintf(line, sizeof line,
                  "scene %.1f, context %.1f, renderer %.1f, select %.1f, program %.1f, first draw %.1f, "
                  "draw %.1f, read-back %.1f, png %.1f; in process since the command began %.1f",
                  t.scene, t.context, t.renderer, t.image.select_ms, t.image.program_ms, t.image.first_draw_ms,
                  t.image.draw_ms, t.image.read_back_ms, t.png, ms_since(session.start));
    std::cerr << "phonglab render: timings (ms) of " << shown(output) << ": " << line << '\n';
}

// Draws one picture and writes it. Throws UsageError or gl::GlError when this picture
// fails, NoContext when none can be drawn.
void render_job(RenderSession& session, const Job& job, const Overrides& overrides,
                const RenderOptions& options, bool batch) {
    session.times = StepTimes{};
    Clock::time_point start = Clock::now();
    const Prepared p = prepare(job, overrides, options);
    const ObjScene* obj = mesh_for(session, p);
    const CustomMesh* custom = obj ? &obj->mesh : nullptr;
    Scene scene = p.scene;
    // A screenshot of an OBJ in its own materials holds them as they were drawn (edits the MTL
    // may not have): those, unless --obj names the model; else the MTL's.
    if (obj && (!options.obj.empty() || scene.mesh_materials.empty())) scene.mesh_materials = obj->materials;
    if (!obj) scene.mesh_materials.clear();
    load_texture(session, p);
    session.times.scene = ms_since(start);
    start_gl(session, options);
    const std::string key = p.texture.string();
    session.renderer->set_diffuse_texture(p.texture.empty() ? nullptr : &*session.texture,
                                          p.texture.empty() ? std::string() : key);
    session.renderer->set_mesh_textures(obj ? obj->texture_images() : std::map<std::string, const Image*>{});
    // Nor may the picture replace a file this job reads: its texture, its OBJ, the OBJ's material
    // libraries or their textures.
    std::vector<fs::path> read_too = {p.texture, fs::path(p.obj)};
    if (obj) {
        for (const fs::path& library : obj->libraries) read_too.push_back(library);
        for (const auto& [path, image] : obj->textures) read_too.push_back(path);
    }
    if (const auto input = replaced_input(job.output, read_too)) {
        throw UsageError{"-o " + shown(job.output) + ": is " + shown(*input) +
                         ", which this picture reads; write the picture elsewhere"};
    }
    const Image image = options.timings
                            ? session.renderer->render_image_timed(scene, p.width, p.height, custom, session.times.image)
                            : session.renderer->render_image(scene, p.width, p.height, custom);
    const ShotSettings shot{p.width, p.height, p.obj, session.gl->info.renderer, session.gl->info.version,
                            session.gl->backend};
    start = Clock::now();
    const Status written = write_png(job.output, image, shot_text(p.name, p.scene, shot));
    if (!written) throw UsageError{written.error().message};
    session.times.png = ms_since(start);
    if (options.timings) print_timings(session, job.output);
    if (!batch) std::cout << job.output.string() << '\n';
}

}  // namespace

CLI::App* add_render_command(CLI::App& app, RenderOptions& options) {
    CLI::App* render = app.add_subcommand(
        "render", "Render presets (or the defaults, or phonglab screenshots) headless to PNG files");
    render->add_option("inputs", options.inputs,
                       "Preset files (.json) or presets' names as `phonglab presets` lists them, "
                       "phonglab PNGs (re-rendered from their metadata) or folders of them; none: "
                       "the built-in defaults");
    render->add_option("-o,--output", options.output,
                       "PNG file to write; a folder when there are several inputs or a folder")->required();
    render->add_option("--size", options.size, "Image size as WIDTHxHEIGHT (default: a screenshot's own, else 512x512)");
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
    render->add_option("--shading", options.shading,
                       "Shading frequency: flat, vertex (Gouraud) or fragment (Phong shading, default)");
    render->add_flag("--auto-tessellation", options.auto_tessellation,
                     "Choose the tessellation level from the image size (at most 64 pixels per visible triangle)");
    render->add_option("--msaa", options.msaa, "Samples per pixel for silhouettes: 1 (off), 4 or 8")
        ->check(CLI::IsMember({1, 4, 8}));
    render->add_flag("--float-target", options.float_target,
                     "Draw into RGBA16F and tone map in a second pass (HDR survives until tone mapping)");
    render->add_option("--max-error", options.max_error,
                       "Accuracy budget: the most an interior pixel may differ from the ground truth, in 8-bit levels "
                       "(0 to 16); the shading frequency, tessellation, exact sphere, exact teapot and exact torus are chosen to meet it at the "
                       "picture's size (0: manual, as the other flags and the preset say)");
    render->add_option("--max-edge-error", options.max_edge_error,
                       "Silhouette budget: the most the outline's pixels may differ on average from a perfectly "
                       "antialiased edge, in 8-bit levels (0 to 32); MSAA is chosen to meet it (0: --msaa and the "
                       "preset say)");
    render->add_flag("--exact-sphere", options.exact_sphere,
                     "Ray-cast the analytic sphere per pixel (no tessellation error; spheres only)");
    render->add_flag("--exact-teapot", options.exact_teapot,
                     "Move each pixel onto the teapot's Bezier patches and shade it with their normal (only the "
                     "outline keeps the tessellation's error; the teapot only)");
    render->add_flag("--exact-torus", options.exact_torus,
                     "Move each pixel onto the analytic torus and shade it with its normal (only the outline "
                     "keeps the tessellation's error; the torus only)");
    render->add_option("--specular", options.specular,
                       "Specular model: phong (default, r.v) or blinn (n.h with exponent 4 sh)");
    render->add_option("--texture", options.texture,
                       "Diffuse texture (PNG, JPEG, BMP, TGA) multiplying m_d, instead of the preset's "
                       "material.diffuse_texture; relative to the working folder");
    render->add_flag("--generic-shader", options.generic_shader,
                     "Draw with the generic uber-shader (all light types in a loop, terms behind uniforms) instead of "
                     "the program specialised to the scene; the same picture within 1 level");
    render->add_flag("--texture-ambient", options.texture_ambient,
                     "The diffuse texture multiplies m_a too (no effect without a texture)");
    add_backend_flags(*render, options.backend, options.gpu);
    render->add_flag("--verbose", options.verbose, "Print the headless backend and GL renderer chosen (stderr)");
    render->add_flag("--timings", options.timings,
                     "Print where each picture's time went (stderr): scene loading, context, renderer, quality "
                     "selection, program build, first draw (JIT), a second draw, read-back, PNG");
    return render;
}

int run_render(const RenderOptions& options) {
    Overrides overrides;
    std::vector<Job> jobs;
    try {
        set_command_headless_options(headless_options_from_flags(options.backend, options.gpu));
    } catch (const gl::GlError& error) {
        std::cerr << "phonglab render: " << error.what() << '\n';
        return 2;
    }
    try {
        overrides = check_overrides(options);
        jobs = plan(options);
    } catch (const UsageError& error) {
        std::cerr << "phonglab render: " << error.message << '\n';
        return 2;
    }
    const bool batch = jobs.size() > 1 || options.inputs.size() > 1;
    if (jobs.empty()) {
        std::cerr << "phonglab render: no presets or PNGs in " << shown(options.inputs.front()) << '\n';
        return 2;
    }

    RenderSession session;
    std::vector<std::string> failures;
    const Progress progress(jobs.size());
    for (std::size_t i = 0; i < jobs.size(); ++i) {
        const Job& job = jobs[i];
        progress.step(i, job.input);
        try {
            render_job(session, job, overrides, options, batch);
        } catch (const NoContext& error) {
            // Nothing can be drawn at all: stop before anything is written.
            progress.done();
            std::cerr << "phonglab render: " << error.message << '\n';
            return 2;
        } catch (const UsageError& error) {
            failures.push_back(error.message);
            if (!batch) std::cerr << "phonglab render: " << error.message << '\n';
        } catch (const gl::GlError& error) {
            // A program that does not build, a framebuffer or texture GL refuses: this picture
            // fails (no file written), the context stays usable for the others.
            failures.push_back(shown(job.input) + ": " + error.what());
            if (!batch) std::cerr << "phonglab render: " << error.what() << '\n';
        }
    }
    progress.done();
    if (batch) {
        std::cout << (jobs.size() - failures.size()) << " of " << jobs.size() << " rendered into " << options.output << '\n';
        if (!failures.empty()) {
            std::cerr << "phonglab render: " << failures.size() << " of " << jobs.size() << " failed:\n";
            for (const std::string& f : failures) std::cerr << "  " << f << '\n';
        }
    }
    return failures.empty() ? 0 : 2;
}

}  // namespace phonglab
