// The shading probe: the GPU's evaluation of the Phong model (shaders/phong_model.glsl, through
// phong_common.glsl's phong()) at inputs of the caller's choosing, read back as 32-bit floats.
// It is how the GPU is checked against the CPU reference at the extremes (zero, tiny, huge and
// non-finite vectors, the horizon, shininess 0 to 1e5) without geometry in between: each input
// pair reaches the fragment shader bit for bit, from an RGB32F texture, or as constants the
// compiler folds.
#pragma once

#include "renderer/gl/handles.hpp"
#include "core/scene/scene.hpp"
#include "renderer/reference/phong_reference.hpp"
#include "renderer/reference/stability.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <map>
#include <span>
#include <string>
#include <vector>

namespace phonglab::gl {

using stability::ShadingInput;

enum class ProbeFolding : unsigned char {
    Uniforms,  // the material and light are uniforms, the inputs come from textures
    Scene,     // the material and light are constants (FOLDED_MATERIAL, FOLDED_LIGHT)
    All,       // and so are the inputs: one program per input, everything can fold
};

struct ProbeSettings {
    SpecularModel specular = SpecularModel::Phong;
    PowerForm power = PowerForm::Stable;
    ProbeFolding folding = ProbeFolding::Uniforms;
    bool mapped = false;  // rgb through the output mapping (tone map, encoding)
    OutputSettings output;
};

class ShadingProbe {
public:
    ShadingProbe();  // needs a current GL 3.3 context

    // One result per input: rgb = phong(n, v), linear (or mapped), every term switched on;
    // a = the specular factor. Throws ShaderError or GlError.
    std::vector<glm::vec4> evaluate(const Material& material, const Light& light,
                                    std::span<const ShadingInput> inputs, const ProbeSettings& settings);

private:
    const Program& program(const std::string& defines);
    std::map<std::string, Program> programs_;
    VertexArray empty_vertex_array_;
};

}  // namespace phonglab::gl
