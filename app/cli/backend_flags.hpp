// --backend and --gpu, as every command that draws headless takes them (render, bench).
#pragma once

#include "renderer/headless/headless_context.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace phonglab {

inline void add_backend_flags(CLI::App& command, std::optional<std::string>& backend, std::optional<int>& gpu) {
    command.add_option("--backend", backend,
                       "Headless OpenGL: auto (a GPU through EGL, else OSMesa, else EGL surfaceless), egl, osmesa "
                       "or surfaceless (default: PHONGLAB_BACKEND, else auto; phonglab info lists what starts)");
    command.add_option("--gpu", gpu,
                       "The EGL device to draw on, by index (phonglab info lists them; default: PHONGLAB_EGL_DEVICE, "
                       "else the first hardware device)");
}

}  // namespace phonglab
