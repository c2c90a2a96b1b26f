#include "renderer/gl/debug.hpp"

#include <glad/gl.h>

#include <deque>
#include <mutex>
#include <sstream>

namespace phonglab::gl {
namespace {

std::mutex g_mutex;
std::deque<std::string> g_messages;
constexpr std::size_t kMaxMessages = 64;

const char* error_name(GLenum error) {
    switch (error) {
        case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
        default: return "unknown GL error";
    }
}

const char* severity_name(GLenum severity) {
    switch (severity) {
        case GL_DEBUG_SEVERITY_HIGH: return "high";
        case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
        case GL_DEBUG_SEVERITY_LOW: return "low";
        default: return "note";
    }
}

void GLAD_API_PTR on_debug_message(GLenum, GLenum type, GLuint id, GLenum severity,
                                   GLsizei length, const GLchar* message, const void*) {
    std::ostringstream line;
    line << "GL debug (" << severity_name(severity) << (type == GL_DEBUG_TYPE_ERROR ? ", error" : "")
         << ", id " << id << "): " << std::string(message, static_cast<std::size_t>(length));
    std::lock_guard lock(g_mutex);
    g_messages.push_back(line.str());
    if (g_messages.size() > kMaxMessages) g_messages.pop_front();
}

}  // namespace

void check_errors(const char* where) {
    std::string errors;
    for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
        if (!errors.empty()) errors += ", ";
        errors += error_name(error);
    }
    if (errors.empty()) return;
    std::string message = std::string(where) + ": " + errors;
    for (const std::string& line : take_debug_messages()) message += "\n  " + line;
    throw GlError(message);
}

void enable_debug_output() {
    if (!GLAD_GL_KHR_debug) return;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    // Notifications are chatty and say nothing is wrong.
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr,
                          GL_FALSE);
}

std::vector<std::string> take_debug_messages() {
    std::lock_guard lock(g_mutex);
    std::vector<std::string> out(g_messages.begin(), g_messages.end());
    g_messages.clear();
    return out;
}

}  // namespace phonglab::gl
