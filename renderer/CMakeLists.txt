# phonglab_reference: the Phong model on the CPU, in double (reference/), and which shader
# features a scene needs (shader_features). GL-free, like the core.
add_library(phonglab_reference STATIC
  shader_features.cpp
  reference/reference_renderer.cpp
  reference/stability.cpp
  reference/rect_budget.cpp
)
target_compile_options(phonglab_reference PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_reference PUBLIC phonglab_core)

# phonglab_gl: everything that talks to OpenGL (gl/), through the glad loader, and the
# headless contexts (headless/).
add_library(phonglab_gl STATIC
  gl/loader.cpp
  gl/debug.cpp
  gl/handles.cpp
  gl/shader.cpp
  gl/offscreen_target.cpp
  gl/gpu_timer.cpp
  gl/phong_renderer.cpp
  gl/heap_retention.cpp
  gl/program_cache.cpp
  gl/speed_check.cpp
  gl/draw_buffers.cpp
  gl/mesh_cache.cpp
  gl/renderer_seams.cpp
  gl/shading_probe.cpp
  gl/window_frame.cpp
  gl/image_texture.cpp
  headless/headless_context.cpp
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
target_link_libraries(phonglab_gl PUBLIC phonglab_reference phonglab_glad)
# Each headless backend the configuration found (CMakeLists.txt), and the macros the seam reads.
target_compile_definitions(phonglab_gl PRIVATE
  PHONGLAB_HAVE_OSMESA=$<BOOL:${PHONGLAB_HAVE_OSMESA}> PHONGLAB_HAVE_EGL=$<BOOL:${PHONGLAB_HAVE_EGL}>)
if(PHONGLAB_HAVE_OSMESA)
  target_sources(phonglab_gl PRIVATE headless/osmesa_context.cpp)
  target_link_libraries(phonglab_gl PRIVATE PkgConfig::OSMESA)
endif()
if(PHONGLAB_HAVE_EGL)
  target_sources(phonglab_gl PRIVATE headless/egl_context.cpp)
  target_link_libraries(phonglab_gl PRIVATE PkgConfig::EGL)
endif()
