// EditorSession's command handlers: what the frame's UI (ui::Commands) and script line asked for,
// carried out after the frame is shown; each reports its outcome back to the editor.
#include "app/editor/editor_session.hpp"

#include "app/editor/recent_files.hpp"
#include "app/user_dirs.hpp"
#include "core/support/atomic_file.hpp"
#include "core/imaging/png_io.hpp"
#include "core/support/file_read.hpp"
#include "core/geometry/mesh_pick.hpp"
#include "presets/mtl_reader.hpp"
#include "presets/obj_materials.hpp"
#include "presets/preset_export.hpp"
#include "presets/shot_metadata.hpp"
#include "renderer/gl/debug.hpp"
#include "renderer/gl/window_frame.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <system_error>
#include <variant>

namespace phonglab {
namespace {

// Wall time of drawing the scene into a WxH target and waiting for it (glFinish), median of n.
double median_draw_ms(gl::PhongRenderer& renderer, const Scene& scene, int width, int height, int n,
                      const CustomMesh* custom) {
    const gl::OffscreenTarget target(width, height);
    renderer.render(scene, target, custom);  // warm-up: mesh upload, first-use compilation
    gl::finish();
    std::vector<double> times;
    for (int i = 0; i < n; ++i) {
        const auto start = std::chrono::steady_clock::now();
        renderer.render(scene, target, custom);
        gl::finish();
        const auto took = std::chrono::steady_clock::now() - start;
        times.push_back(std::chrono::duration<double, std::milli>(took).count());
    }
    std::nth_element(times.begin(), times.begin() + std::ptrdiff_t(times.size() / 2), times.end());
    return times[times.size() / 2];
}

}  // namespace

void EditorSession::carry_out_commands() {
    const ui::Commands& c = asked_.commands;
    if (c.load_obj) load_obj(*c.load_obj);
    if (obj_job_) poll_obj_load();
    if (c.started_new) open_file_ = OpenFile{};
    if (c.measure_accuracy) measure_accuracy();
    if (c.pin_a) pin_a(*c.pin_a);
    if (c.load_a) load_a(*c.load_a);
    if (c.clear_a) clear_a();
    if (c.clear_obj) clear_obj();
    if (c.open) open_preset(*c.open, false);
    if (c.apply_material) apply_material(c.apply_material->path, c.apply_material->with_lights);
    if (c.dropped_png) open_dropped_png(*c.dropped_png);
    if (c.export_material) export_material(*c.export_material);
    if (c.reload) open_preset(*c.reload, true);
    if (c.recovery && pending_recovery_) answer_recovery(*c.recovery);
    if (c.save) save(*c.save);
    if (c.save_materials) save_materials();
    if (c.materials_to_folder) save_materials_as_presets(*c.materials_to_folder);
    if (c.pick) pick(*c.pick);
    if (c.screenshot) take_screenshot(*c.screenshot);
    if (asked_.diff_shot) save_diff_shot(*asked_.diff_shot);
    if (asked_.time_preview) time_preview(*asked_.time_preview);
    if (asked_.memory) sample_memory(*asked_.memory);
    if (c.open || c.apply_material || c.dropped_png || c.save || c.save_materials || c.materials_to_folder || c.pick || c.screenshot || c.load_obj || c.clear_obj || c.pin_a || c.load_a ||
        c.clear_a || c.measure_accuracy) {
        frames_to_draw_ = 3;
    }
    if (c.quit || asked_.force_quit) {
        quitting_ = true;
        glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
}

// An OBJ file loads on a thread of its own (a script's, at once, so that its next line sees it);
// the frames go on, showing how far it has got, and it shows when done.
void EditorSession::load_obj(const std::filesystem::path& path) {
    if (obj_job_) {
        editor_.failed("still loading " + obj_job_->path().string() + ": one OBJ file at a time");
    } else if (!interactive_) {
        show_obj(path, phonglab::load_obj(path));
    } else {
        obj_job_ = std::make_unique<ObjLoadJob>(path);
    }
}

void EditorSession::poll_obj_load() {
    if (std::optional<ObjLoadResult> loaded = obj_job_->poll()) {
        const std::filesystem::path path = obj_job_->path();
        obj_job_.reset();
        show_obj(path, std::move(*loaded));
    } else {
        char percent[16];
        std::snprintf(percent, sizeof percent, "%.0f%%", 100.0 * obj_job_->progress());
        editor_.info("loading " + obj_job_->path().string() + ": " + percent);
    }
}

void EditorSession::show_obj(const std::filesystem::path& path, ObjLoadResult obj) {
    if (!obj.mesh.ok()) {
        editor_.failed(obj.mesh.error().message);  // the preview keeps what it showed
        return;
    }
    std::error_code time_ec;
    const auto stamp = std::filesystem::last_write_time(path, time_ec);
    ObjMaterials materials = read_obj_materials(path.string(), *obj.mesh, obj.libraries);
    mesh_textures_ = load_material_textures(path.string(), materials.materials, materials.warnings);
    std::map<std::string, const Image*> images;
    for (const auto& [key, image] : mesh_textures_) images.emplace(key, &image);
    try {
        renderer_.set_mesh_textures(images);
    } catch (const gl::GlError& e) {
        materials.warnings.push_back(e.what());
    }
    obj.warnings.insert(obj.warnings.end(), materials.warnings.begin(), materials.warnings.end());
    obj_mesh_ = make_custom_mesh(path.string() + "@" + std::to_string(stamp.time_since_epoch().count()),
                                 std::move(obj.mesh).value());
    obj_libraries_ = std::move(obj.libraries);
    obj_library_of_ = std::move(materials.library);
    std::uint32_t current = std::uint32_t(obj_mesh_->mesh.indices.size() / 3);
    for (const std::uint32_t t : materials.triangles) current -= t;
    editor_.obj_shown(path, std::move(materials.materials), std::move(materials.triangles), current);
    editor_.info("showing " + path.string() +
                 (obj.warnings.empty() ? "" : " (" + obj.warnings.front() + ")"));
    frames_to_draw_ = std::max(frames_to_draw_, 3);
}

void EditorSession::measure_accuracy() {
    try {
        const std::string text = ab_.measure_accuracy(editor_.scene(), preview_);
        editor_.accuracy_result(text, ab_.accuracy_frame());
        if (asked_.print_accuracy) std::cout << "measure-accuracy: " << text << std::endl;
    } catch (const gl::GlError& e) {
        editor_.failed(e.what());
    }
}

void EditorSession::pin_a(const Scene& scene) {
    ab_.pin(scene);
    editor_.a_is(ui::ASource::Pinned, "pinned " + editor_.document_name());
}

void EditorSession::load_a(const std::filesystem::path& path) {
    if (const Status loaded = ab_.load_picture(path); !loaded) {
        editor_.failed(loaded.error().message);
    } else {
        editor_.a_is(ui::ASource::Picture, path.string());
    }
}

void EditorSession::clear_a() {
    ab_.clear();
    editor_.a_is(ui::ASource::None, "");
}

void EditorSession::clear_obj() {
    obj_mesh_.reset();
    obj_libraries_.clear();
    obj_library_of_.clear();
    mesh_textures_.clear();
    renderer_.set_mesh_textures({});
    editor_.obj_shown(std::nullopt);
}

// File > Open, and Reload when the open file changed on disk. A reload is of the file saved in
// place already; an opened file is saved in place unless it is a built-in preset or a PNG.
void EditorSession::open_preset(const std::filesystem::path& path, bool reload) {
    PresetResult result = load_scene_file(path, editor_.scene());
    if (!result.ok()) {
        editor_.failed(result.error().message);
    } else {
        const Preset& preset = result.value();
        open_file_ = {preset.name, preset.sections};
        // A preset without a view block says nothing of the quality: the user's mode stays.
        Scene scene = preset.scene;
        if (!preset.sections.view) scene.quality = editor_.scene().quality;
        editor_.loaded(scene, path, reload || can_save_in_place(path));
        if (reload) editor_.info("reloaded " + path.string());
        else remember_recent(path);
    }
    disk_watch_.restamp(editor_.file());
}

// A click on a preset: its material (and lights) into the scene being edited; a file that does
// not load changes nothing.
void EditorSession::apply_material(const std::filesystem::path& path, bool with_lights) {
    if (extension_lower(path) == ".mtl") {
        // An MTL file (dropped on the window): its first material, its texture relative to it.
        const Result<MtlImport> mtl = load_mtl(path);
        if (!mtl) return editor_.failed(mtl.error().message);
        const MtlMaterial& first = mtl.value().materials.front();
        Material material = first.material;
        if (!material.diffuse_texture.empty()) {
            material.diffuse_texture = (path.parent_path() / material.diffuse_texture).lexically_normal().string();
        }
        editor_.material_applied(material, nullptr, first.name, /*with_texture=*/true);
        const std::size_t more = mtl.value().materials.size() - 1;
        if (more > 0) {
            editor_.info("applied " + first.name + ", the first of " + std::to_string(more + 1) + " materials in " +
                         path.filename().string() + " (phonglab import makes a preset of each)");
        }
        return;
    }
    PresetResult result = load_scene_file(path, editor_.scene());
    if (!result.ok()) return editor_.failed(result.error().message);
    const Preset& preset = result.value();
    editor_.material_applied(preset.scene.material, with_lights ? &preset.scene.lights : nullptr,
                             preset.name.empty() ? path.stem().string() : preset.name);
}

// A PNG dropped on the window: a phonglab screenshot opens as its preset; any other picture
// becomes the edited material's texture.
void EditorSession::open_dropped_png(const std::filesystem::path& path) {
    PngText text;
    const Result<Image> image = read_png(path, &text);
    if (!image) return editor_.failed(image.error().message);
    if (text.count(kShotPresetKey) != 0 || text.count(kShotRenderKey) != 0) return editor_.open(path);
    editor_.use_texture(path);
}

void EditorSession::answer_recovery(ui::RecoveryChoice choice) {
    if (choice == ui::RecoveryChoice::Restore) {
        std::optional<Scene> on_disk;
        if (pending_recovery_->file) {
            PresetResult result = load_scene_file(*pending_recovery_->file);
            if (result.ok()) on_disk = result.value().scene;
        }
        open_file_ = pending_recovery_->open_file;
        editor_.recovered(pending_recovery_->scene, pending_recovery_->file,
                          pending_recovery_->origin, on_disk);
        autosave_.adopt(editor_.scene(), editor_.edits(), glfwGetTime());
        disk_watch_.restamp(editor_.file());
    } else {
        remove_recovery_file();
        editor_.info("discarded the unsaved changes of the last run");
    }
    pending_recovery_.reset();
    autosave_.hold(false);
    frames_to_draw_ = 3;
}

// What a save to `path` writes as the preset's name and blocks: the open file's, but a Save As
// to another file names the preset after it ("warm-gold.json": "warm gold"), so that the
// browser never shows two presets of one name.
OpenFile EditorSession::saved_as(const std::filesystem::path& path) const {
    OpenFile file = open_file_;
    std::error_code ec;
    const bool same = editor_.file() && std::filesystem::equivalent(*editor_.file(), path, ec);
    if (!same) file.name = preset_name_of_file(path);
    return file;
}

void EditorSession::save(const std::filesystem::path& path) {
    const Status writable = refuse_inputs(path, false);
    if (!can_save_in_place(path)) {
        editor_.failed(path.string() + ": cannot save: a built-in preset or a PNG; "
                       "choose a file in your preset folder");
    } else if (!writable) {
        editor_.failed(writable.error().message);
    } else if (const Status saved = save_scene(path, editor_.scene(), saved_as(path)); !saved) {
        editor_.failed(saved.error().message);
    } else {
        open_file_ = saved_as(path);
        editor_.saved(path);
        disk_watch_.restamp(editor_.file());
        thumbnails_.forget(path);
        presets_ = list_presets(library_dir(), user_preset_dir());
        remember_recent(path);
    }
}

void EditorSession::remember_recent(const std::filesystem::path& path) {
    remember_recent_file(recent_files_, path);
    save_recent_files(config_dir() / "recent.json", recent_files_);
    editor_.set_recent_files(recent_files_);
}

// File -> Export material: the edited material, named as the preset (or the OBJ's material).
void EditorSession::export_material(const ui::Commands::Export& request) {
    const ExportFormat format = request.format == ui::ExportKind::Mtl    ? ExportFormat::Mtl
                                : request.format == ui::ExportKind::Glsl ? ExportFormat::Glsl
                                                                         : ExportFormat::Threejs;
    if (const Status writable = refuse_inputs(request.path, true); !writable) return editor_.failed(writable.error().message);
    const int selected = editor_.selected_material();
    const std::string name = selected >= 0 ? editor_.scene().mesh_materials[std::size_t(selected)].name
                             : !open_file_.name.empty() ? open_file_.name
                                                        : std::string("untitled");
    const ExportResult result = phonglab::export_material(format, name, editor_.edited_material());
    if (const auto written = write_file_atomically(request.path, result.text); !written) {
        return editor_.failed(request.path.string() + ": cannot export: " + written.error().describe());
    }
    std::string message = "exported " + name + " to " + request.path.string();
    if (!result.warnings.empty()) {
        message += " (" + result.warnings.front() +
                   (result.warnings.size() > 1 ? "; " + std::to_string(result.warnings.size() - 1) + " more" : "") + ")";
    }
    editor_.info(message);
}

// Save for the OBJ's materials: back into their MTL files, only the values phonglab edits.
void EditorSession::save_materials() {
    Result<std::vector<std::string>> saved =
        save_obj_materials(obj_libraries_, obj_library_of_, editor_.scene().mesh_materials);
    if (!saved) return editor_.failed(saved.error().message);
    const std::vector<std::string>& changed = *saved;
    std::string message = changed.empty() ? "the MTL files already hold these materials" : "saved " + changed.front();
    if (changed.size() > 1) message += " and " + std::to_string(changed.size() - 1) + " more statements";
    editor_.materials_saved(message);
}

// Save As for the OBJ's materials: a preset each, in a folder (made if missing), never
// replacing a file there (a name taken gets -2, -3, ...).
void EditorSession::save_materials_as_presets(const std::filesystem::path& folder) {
    MtlImport materials;
    const std::string obj = editor_.obj() ? editor_.obj()->filename().string() : "the model";
    for (const NamedMaterial& m : editor_.scene().mesh_materials) {
        MtlMaterial as_read;
        as_read.name = m.name;
        as_read.material = m.material;
        as_read.origin = obj;
        materials.materials.push_back(std::move(as_read));
    }
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) return editor_.failed(folder.string() + ": cannot make the folder: " + ec.message());
    const std::filesystem::path mtl = obj_libraries_.empty() ? std::filesystem::path() : obj_libraries_.front().path;
    Result<ImportReport> report = import_mtl(materials, mtl, folder, false);
    if (!report) return editor_.failed(report.error().message);
    if (!report->errors.empty()) return editor_.failed(report->errors.front());
    std::size_t kept = 0;
    for (const ImportedFile& f : report->written) kept += f.kept.empty() ? 0 : 1;
    editor_.info("wrote " + std::to_string(report->written.size()) + " presets to " + folder.string() +
                 (kept ? " (" + std::to_string(kept) + " under a new name: a file had the name)" : ""));
    presets_ = list_presets(library_dir(), user_preset_dir());
}

// A click on the model: the material under the cursor goes under the Material panel.
void EditorSession::pick(ui::PickRequest request) {
    if (!obj_mesh_) return;
    if (request.width <= 0 || request.height <= 0) {
        request.width = preview_.width();
        request.height = preview_.height();
    }
    const Scene& scene = editor_.scene();
    const std::optional<std::size_t> triangle = pick_triangle(obj_mesh_->mesh, scene.transform, scene.camera,
                                                              request.width, request.height, request.x, request.y);
    editor_.picked(triangle ? std::optional(group_of_triangle(obj_mesh_->mesh, *triangle)) : std::nullopt);
}

namespace {

// The request's path, or for a numbered screenshot the first of PATH, STEM-2.EXT, STEM-3.EXT, ...
// that nothing is at.
std::filesystem::path screenshot_path(const ui::ScreenshotRequest& request) {
    if (!request.numbered) return request.path;
    const std::filesystem::path& base = request.path;
    std::filesystem::path candidate = base;
    std::error_code ec;
    for (int n = 2; std::filesystem::symlink_status(candidate, ec).type() != std::filesystem::file_type::not_found &&
                    n < 100000;
         ++n) {
        candidate = base.parent_path() / (base.stem().string() + "-" + std::to_string(n) + base.extension().string());
    }
    return candidate;
}

}  // namespace

void EditorSession::take_screenshot(const ui::ScreenshotRequest& asked) {
    ui::ScreenshotRequest request = asked;
    request.path = screenshot_path(asked);
    try {
        const Image shot =
            renderer_.render_image(editor_.scene(), request.width, request.height, custom_mesh());
        const std::string name = editor_.file() ? editor_.file()->stem().string() : "untitled";
        const std::string obj =
            editor_.obj() ? std::filesystem::absolute(*editor_.obj()).lexically_normal().string()
                          : std::string();
        const ShotSettings settings{request.width, request.height, obj, info_.renderer, info_.version, "window"};
        Status written = refuse_inputs(request.path, true);
        if (written) written = write_png(request.path, shot, shot_text(name, editor_.scene(), settings));
        if (written) {
            editor_.info("screenshot " + std::filesystem::absolute(request.path).lexically_normal().string());
        } else {
            editor_.failed(written.error().message);
        }
    } catch (const std::exception& e) {
        editor_.failed(e.what());
    }
}

void EditorSession::save_diff_shot(const std::filesystem::path& path) {
    Status written = Error{"diff-shot: no diff to save (pin A and compare diff first)"};
    if (ab_.diff_image()) {
        written = refuse_inputs(path, true);
        if (written) written = write_png(path, *ab_.diff_image());
    }
    if (!written) {
        editor_.failed(written.error().message);
        std::cerr << "phonglab edit: " << written.error().message << '\n';
    }
}

void EditorSession::time_preview(const EditorScript::Step::Timing& timing) {
    int w = timing.width, h = timing.height;
    if (w == 0) glfwGetFramebufferSize(window_, &w, &h);
    std::cout << "time-preview " << w << "x" << h << ": median "
              << median_draw_ms(renderer_, editor_.scene(), w, h, timing.frames, custom_mesh())
              << " ms over " << timing.frames << " draws (glFinish each)" << std::endl;
}

// `memory PATH` (the editor soak): after the frame's GL work is done.
void EditorSession::sample_memory(const EditorScript::Step::Memory& memory) {
    gl::finish();
    std::vector<std::string> gl_errors;
    try {
        gl::check_errors("memory");
    } catch (const gl::GlError& e) {
        gl_errors.push_back(e.what());
    }
    for (const std::string& m : gl::take_debug_messages()) {
        if (m.find(", error,") != std::string::npos) gl_errors.push_back(m);
    }
    if (const Status sampled = append_memory_sample(memory, gl_errors); !sampled) {
        std::cerr << "phonglab edit: " << sampled.error().message << '\n';
    }
}

// No file the editor writes may replace one it reads: the open preset (but for Save), the
// texture, the OBJ shown. The error names both; nothing is written then.
Status EditorSession::refuse_inputs(const std::filesystem::path& out, bool preset_too) const {
    const std::filesystem::path none;
    const std::filesystem::path inputs[] = {
        std::filesystem::path(texture_key_), editor_.obj().value_or(none),
        preset_too ? editor_.file().value_or(none) : none};
    if (const auto input = replaced_input(out, inputs)) {
        return Error{out.string() + ": is " + input->string() +
                     ", which the editor reads; write elsewhere (nothing was written)"};
    }
    return {};
}

}  // namespace phonglab
