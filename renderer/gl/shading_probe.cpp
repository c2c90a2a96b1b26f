#include "renderer/gl/shading_probe.hpp"

#include "renderer/gl/debug.hpp"
#include "renderer/gl/phong_renderer.hpp"
#include "renderer/gl/shader.hpp"
#include "renderer/shader_features.hpp"

#include "phonglab_shaders.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>

namespace phonglab::gl {
namespace {

constexpr int kMaxWidth = 1024;  // inputs are laid out in rows of at most this many pixels

// The exact bits, NaN and infinity included (no decimal literal spells those).
std::string vec3_literal(const glm::vec3& v) {
    char text[160];
    std::snprintf(text, sizeof text, "vec3(uintBitsToFloat(0x%08xu), uintBitsToFloat(0x%08xu), uintBitsToFloat(0x%08xu))",
                  std::bit_cast<std::uint32_t>(v.x), std::bit_cast<std::uint32_t>(v.y), std::bit_cast<std::uint32_t>(v.z));
    return text;
}

Texture upload(const std::vector<glm::vec3>& values, int width, int height) {
    Texture texture = make_texture();
    glBindTexture(GL_TEXTURE_2D, texture.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB32F, width, height, 0, GL_RGB, GL_FLOAT, values.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    return texture;
}

}  // namespace

ShadingProbe::ShadingProbe() : empty_vertex_array_(make_vertex_array()) {}

const Program& ShadingProbe::program(const std::string& defines) {
    if (auto it = programs_.find(defines); it != programs_.end()) return it->second;
    const std::string prefix = "#version 330 core\n" + defines + shader_library();
    const Shader vertex = compile_shader(GL_VERTEX_SHADER, prefix + std::string(phonglab_shaders::tonemap_vert), "probe.vert");
    const Shader fragment =
        compile_shader(GL_FRAGMENT_SHADER, prefix + std::string(phonglab_shaders::probe_frag), "probe.frag");
    // Programs that fold their inputs are used once.
    if (defines.find("PROBE_N") != std::string::npos) programs_.clear();
    return programs_.emplace(defines, link_program(vertex, fragment, "probe")).first->second;
}

std::vector<glm::vec4> ShadingProbe::evaluate(const Material& material, const Light& light,
                                              std::span<const ShadingInput> inputs, const ProbeSettings& settings) {
    std::vector<glm::vec4> results(inputs.size());
    if (inputs.empty()) return results;
    // Exactly this light, every term compiled in.
    ShaderFeatures features;
    features.specular_model = settings.specular;
    features.naive_power = settings.power == PowerForm::Naive;
    features.lights = {light.type};
    features.output = settings.output;
    std::string defines = shader_defines(features);
    if (settings.mapped) defines += "#define PROBE_MAPPED\n";
    const std::vector<Light> lights{light};
    if (settings.folding != ProbeFolding::Uniforms) defines += folded_scene_defines(material, lights, ShaderMode::Specialised);

    // One batch through the textures, or one one-pixel draw per input with its values folded.
    const bool fold_inputs = settings.folding == ProbeFolding::All;
    const std::size_t per_draw = fold_inputs ? 1 : inputs.size();
    const int width = static_cast<int>(std::min<std::size_t>(per_draw, kMaxWidth));
    const int height = static_cast<int>((per_draw + kMaxWidth - 1) / kMaxWidth);

    Framebuffer framebuffer = make_framebuffer();
    Texture colour = make_texture();
    glBindTexture(GL_TEXTURE_2D, colour.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, colour.id(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        throw GlError("ShadingProbe: RGBA32F framebuffer incomplete");
    }
    glViewport(0, 0, width, height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_MULTISAMPLE);
    glBindVertexArray(empty_vertex_array_.id());

    for (std::size_t first = 0; first < inputs.size(); first += per_draw) {
        std::string draw_defines = defines;
        Texture normals, views;
        if (fold_inputs) {
            draw_defines += "#define PROBE_N " + vec3_literal(inputs[first].n) + "\n#define PROBE_V " +
                            vec3_literal(inputs[first].v) + "\n";
        } else {
            std::vector<glm::vec3> n(std::size_t(width) * std::size_t(height)), v(n.size());
            for (std::size_t i = 0; i < inputs.size(); ++i) {
                n[i] = inputs[i].n;
                v[i] = inputs[i].v;
            }
            normals = upload(n, width, height);
            views = upload(v, width, height);
        }
        const Program& p = program(draw_defines);
        glUseProgram(p.id());
        set_shading_uniforms(p.id(), material, lights, settings.output, TermSwitches{});
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, normals.id());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, views.id());
        glUniform1i(glGetUniformLocation(p.id(), "u_normals"), 0);
        glUniform1i(glGetUniformLocation(p.id(), "u_views"), 1);
        glDrawArrays(GL_TRIANGLES, 0, 3);

        std::vector<glm::vec4> pixels(std::size_t(width) * std::size_t(height));
        glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, pixels.data());
        std::copy_n(pixels.begin(), std::min(per_draw, inputs.size() - first), results.begin() + std::ptrdiff_t(first));
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glBindVertexArray(0);
    glUseProgram(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_errors("ShadingProbe::evaluate");
    return results;
}

}  // namespace phonglab::gl
