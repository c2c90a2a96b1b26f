# phonglab_core: GL-free model, math, CPU reference, meshes, images. Never includes GL, ImGui
# or GLFW.
add_library(phonglab_core STATIC
  model.cpp
  params.cpp
  camera.cpp
  mesh.cpp
  mesh_teapot.cpp
  mesh_obj.cpp
  reference_renderer.cpp
  stability.cpp
  shader_features.cpp
  png_io.cpp
  image_file.cpp
  atomic_file.cpp
  file_read.cpp
  utf8.cpp
  image_compare.cpp
  image_diff.cpp
  bench_report.cpp
  bench_scenes.cpp
  process_memory.cpp
)
target_include_directories(phonglab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(phonglab_core PRIVATE ${PHONGLAB_WARNINGS})
target_compile_definitions(phonglab_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
# Threads: ObjLoadJob (mesh_obj.hpp) loads an OBJ file on a thread of its own.
find_package(Threads REQUIRED)
target_link_libraries(phonglab_core PUBLIC glm::glm Threads::Threads PRIVATE PNG::PNG tinyobjloader::tinyobjloader
  nlohmann_json::nlohmann_json)
# stb_image (Debian's libstb-dev: headers in /usr/include/stb, the implementations in -lstb).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
target_link_libraries(phonglab_core PRIVATE PkgConfig::STB)

# phonglab_gl: everything that talks to OpenGL, through the glad loader.
add_library(phonglab_gl STATIC
  gl/loader.cpp
  gl/debug.cpp
  gl/handles.cpp
  gl/shader.cpp
  gl/offscreen_target.cpp
  gl/gpu_timer.cpp
  gl/phong_renderer.cpp
  gl/shading_probe.cpp
  headless/headless_context.cpp
  headless/osmesa_context.cpp
)
phonglab_embed_files(phonglab_gl phonglab_shaders
  shaders/phong_model.glsl
  shaders/phong_common.glsl
  shaders/phong.vert
  shaders/phong.frag
  shaders/tonemap.vert
  shaders/tonemap.frag
  shaders/probe.frag
)
target_compile_options(phonglab_gl PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_gl PUBLIC phonglab_core phonglab_glad PRIVATE PkgConfig::OSMESA)
