// EditorSession's drawing: the preview B (with its failure memo), A and the diff, the browser's
// thumbnails, the window shot.
#include "app/editor/editor_session.hpp"

#include "core/scene/quality_budget.hpp"
#include "renderer/reference/rect_budget.hpp"

#include "core/imaging/image_file.hpp"
#include "core/imaging/png_io.hpp"
#include "presets/preset_io.hpp"
#include "renderer/gl/window_frame.hpp"
#include "renderer/shader_features.hpp"

#include <algorithm>
#include <chrono>
#include <tuple>

namespace phonglab {
namespace {

const std::string kNoMesh;  // the mesh key of the built-in shapes

}  // namespace

void EditorSession::draw_preview() {
    update_texture();
    const ShaderMode mode =
        editor_.generic_shader() ? ShaderMode::Generic : ShaderMode::Specialised;
    if (mode != renderer_.shader_mode()) {
        renderer_.set_shader_mode(mode);
        rendered_scene_.reset();
    }
    ui::PreviewResult wanted = editor_.preview_result();
    if (const auto size = ab_.picture_size()) {
        std::tie(wanted.wanted_width, wanted.wanted_height) = *size;
    }
    draw_ab(draw_b(wanted.wanted_width, wanted.wanted_height));
    if (auto gpu = gpu_timer_.poll_ms()) stats_.push(stats_.gpu_ms, float(*gpu));
    draw_thumbnails();
}

// The diffuse texture the material names, loaded when it changes (resolved against the preset's
// folder). A file that does not load says why; the preview keeps the plain colour (the renderer
// draws no texture it does not hold).
void EditorSession::update_texture() {
    const std::string& named = editor_.scene().material.diffuse_texture;
    const std::filesystem::path preset_file =
        editor_.file().value_or(std::filesystem::current_path() / "new.json");
    const std::string resolved =
        named.empty() ? std::string() : resolve_texture_path(preset_file, named).string();
    if (resolved == texture_key_) return;
    texture_key_ = resolved;
    renderer_.set_diffuse_texture(nullptr, "");
    if (!resolved.empty()) {
        const Result<Image> loaded = load_image_file(resolved);
        if (loaded) {
            try {
                renderer_.set_diffuse_texture(&*loaded, resolved);
            } catch (const gl::GlError& e) {
                editor_.failed(e.what());
            }
        } else {
            editor_.failed(loaded.error().message);
        }
    }
    rendered_scene_.reset();
}

// Draws B at width x height unless it shows the scene already or the same request failed before;
// returns whether it was drawn.
bool EditorSession::draw_b(int width, int height) {
    const std::string& mesh_key = obj_mesh_ ? obj_mesh_->key : kNoMesh;
    const bool failed_before =
        failed_request_ && failed_request_->is(editor_.scene(), mesh_key, renderer_.shader_mode(),
                                               renderer_.has_diffuse_texture(), width, height);
    const bool current = rendered_scene_ && *rendered_scene_ == editor_.scene() &&
                         rendered_mesh_key_ == mesh_key && width == preview_.width() &&
                         height == preview_.height();
    if (width <= 0 || failed_before || current) return false;
    try {
        preview_.resize(width, height);
        const auto start = std::chrono::steady_clock::now();
        gpu_timer_.begin();
        renderer_.render(editor_.scene(), preview_, custom_mesh());
        gpu_timer_.end();
        const std::chrono::duration<float, std::milli> cpu =
            std::chrono::steady_clock::now() - start;
        record_draw(cpu.count());
        rendered_scene_ = editor_.scene();
        rendered_mesh_key_ = mesh_key;
        frames_to_draw_ = std::max(frames_to_draw_, 1);
        failed_request_.reset();
        render_problem_.clear();
        return true;
    } catch (const gl::GlError& e) {
        // The preview keeps the last picture drawn (a draw that throws has not touched it); the
        // same request is not tried again until something changes.
        failed_request_ = PreviewRequest{editor_.scene(), mesh_key, renderer_.shader_mode(),
                                         renderer_.has_diffuse_texture(), width, height};
        render_problem_.report(editor_, e.what());
        frames_to_draw_ = std::max(frames_to_draw_, 1);
        return false;
    }
}

// The Stats panel's numbers for the draw just made.
void EditorSession::record_draw(float cpu_ms) {
    stats_.push(stats_.cpu_ms, cpu_ms);
    stats_.triangles = renderer_.triangle_count();
    // The program drawn: the scene's feature set (what the specialised shader holds), and with an
    // accuracy budget what was chosen for it, and why.
    const Scene& scene = editor_.scene();
    const bool budget = scene.quality.max_error > 0.0;
    const Scene drawn =
        drawn_scene_with_rect_lights(scene, preview_.width(), preview_.height(), custom_mesh());
    stats_.shading_mode = describe(shader_features(drawn, renderer_.shader_mode()));
    if (budget) {
        stats_.shading_mode = choose_quality(scene, preview_.width(), preview_.height(), custom_mesh()).reason +
                              "; " + stats_.shading_mode;
    }
    if (scene.quality.max_edge_error > 0.0) {
        stats_.shading_mode = choose_samples(scene, 8).reason + "; " + stats_.shading_mode;
    }
    // First, where a narrow panel does not cut it off.
    if (renderer_.last_draw_was_slower_fallback()) {
        stats_.shading_mode.insert(0, "generic, measured faster: ");
    }
    stats_.preview_width = preview_.width();
    stats_.preview_height = preview_.height();
}

void EditorSession::draw_ab(bool b_drawn) {
    try {
        if (ab_.update(renderer_, editor_.scene(), preview_, editor_.compare_mode(), editor_.diff_map(), custom_mesh(),
                       b_drawn, editor_.a_own_shape())) {
            editor_.diff_metrics(ab_.metrics());
            frames_to_draw_ = std::max(frames_to_draw_, 1);
        }
    } catch (const gl::GlError& e) {
        render_problem_.report(editor_, e.what());
    }
}

void EditorSession::draw_thumbnails() {
    std::string problem;
    if (thumbnails_.render_missing(presets_, renderer_, editor_.scene(), 2, problem)) {
        frames_to_draw_ = std::max(frames_to_draw_, 1);
    }
    if (!problem.empty()) render_problem_.report(editor_, problem);
}

void EditorSession::take_window_shot(int width, int height) {
    if (!asked_.window_shot) return;
    try {
        Status written = refuse_inputs(*asked_.window_shot, true);
        if (written) written = write_png(*asked_.window_shot, gl::read_window(width, height));
        if (!written) editor_.failed(written.error().message);
    } catch (const std::exception& e) {
        editor_.failed(e.what());
    }
}

}  // namespace phonglab
