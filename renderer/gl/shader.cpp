#include "renderer/gl/shader.hpp"

#include <regex>
#include <sstream>
#include <vector>

namespace phonglab::gl {
namespace {

std::vector<std::string> split_lines(std::string_view text) {
    std::vector<std::string> lines;
    std::string line;
    std::istringstream in{std::string(text)};
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

}  // namespace

std::string annotate_log(std::string_view log, std::string_view source, std::string_view name) {
    const std::vector<std::string> source_lines = split_lines(source);
    // Mesa writes "0:12(5): error: ..."; other drivers "0(12) : error ...".
    static const std::regex reference(R"(^\s*\d+[:(](\d+)\)?)");
    std::ostringstream out;
    for (const std::string& line : split_lines(log)) {
        out << name << ": " << line << '\n';
        std::smatch match;
        if (std::regex_search(line, match, reference)) {
            const std::size_t number = std::stoul(match[1].str());
            if (number >= 1 && number <= source_lines.size()) {
                out << "    " << number << " | " << source_lines[number - 1] << '\n';
            }
        }
    }
    return out.str();
}

Shader compile_shader(GLenum type, std::string_view source, std::string_view name) {
    Shader shader(glCreateShader(type));
    if (!shader) throw ShaderError(std::string(name) + ": glCreateShader failed");
    const char* text = source.data();
    const auto length = static_cast<GLint>(source.size());
    glShaderSource(shader.id(), 1, &text, &length);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (ok != GL_TRUE) {
        GLint log_length = 0;
        glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &log_length);
        std::string log(static_cast<std::size_t>(std::max(log_length, 1)), '\0');
        glGetShaderInfoLog(shader.id(), log_length, nullptr, log.data());
        log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
        throw ShaderError(std::string(name) + ": compilation failed\n" +
                          annotate_log(log, source, name));
    }
    return shader;
}

Program link_program(const Shader& vertex, const Shader& fragment, std::string_view name) {
    Program program(glCreateProgram());
    if (!program) throw ShaderError(std::string(name) + ": glCreateProgram failed");
    glAttachShader(program.id(), vertex.id());
    glAttachShader(program.id(), fragment.id());
    glLinkProgram(program.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    glDetachShader(program.id(), vertex.id());
    glDetachShader(program.id(), fragment.id());
    if (ok != GL_TRUE) {
        GLint log_length = 0;
        glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &log_length);
        std::string log(static_cast<std::size_t>(std::max(log_length, 1)), '\0');
        glGetProgramInfoLog(program.id(), log_length, nullptr, log.data());
        log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
        throw ShaderError(std::string(name) + ": link failed\n" + log);
    }
    return program;
}

}  // namespace phonglab::gl
