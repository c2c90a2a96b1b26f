#include "renderer/gl/renderer_seams.hpp"

#include "core/scene/quality_budget.hpp"
#include "renderer/reference/rect_budget.hpp"

#include <utility>

namespace phonglab::gl {

void RendererSeams::set_source_hook(SourceHook hook) {
    renderer_.programs_.set_source_hook(std::move(hook));
    // The programs dropped were checked without the hook: each is checked again when next built.
    renderer_.speed_check_.forget_checked();
}

void RendererSeams::set_speed_check(bool on, DrawTimer timer) {
    renderer_.speed_check_.set_on(on);
    renderer_.speed_check_.set_timer(std::move(timer));
}

void RendererSeams::render_baseline(const Scene& scene, const OffscreenTarget& target,
                                    const CustomMesh* custom) {
    renderer_.draw(drawn_scene_with_rect_lights(scene, target.width(), target.height(), custom), target,
                   custom, PhongRenderer::Baseline::Constant);
}

void RendererSeams::render_textbook(const Scene& scene, const OffscreenTarget& target, const CustomMesh* custom) {
    renderer_.draw(scene, target, custom, PhongRenderer::Baseline::Textbook);
}

}  // namespace phonglab::gl
