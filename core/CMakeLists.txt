# phonglab_core: the GL-free core. Never includes GL, ImGui or GLFW.
#   scene/     the scene, its parameter table and validation, the camera
#   geometry/  meshes: the built-in shapes, the teapot, OBJ files
#   imaging/   images: PNG files, texture files, difference statistics (image_metrics), comparison
#              and difference images, the perceptual metrics (flip: LDR-FLIP, ssim)
#   support/   files (atomic writes, bounded reads), UTF-8, number text, Result, process memory,
#              parallel_rows
add_library(phonglab_core STATIC
  scene/scene.cpp
  scene/params.cpp
  scene/camera.cpp
  scene/quality_budget.cpp
  scene/light_gizmo.cpp
  scene/light_placement.cpp
  geometry/mesh.cpp
  geometry/mesh_teapot.cpp
  geometry/mesh_obj.cpp
  geometry/mesh_pick.cpp
  imaging/png_io.cpp
  imaging/image_file.cpp
  imaging/image_compare.cpp
  imaging/image_diff.cpp
  imaging/image_metrics.cpp
  imaging/map_legend.cpp
  imaging/colour_hex.cpp
  imaging/flip.cpp
  imaging/ssim.cpp
  imaging/perceptual_diff.cpp
  support/atomic_file.cpp
  support/file_read.cpp
  support/utf8.cpp
  support/number_text.cpp
  support/process_memory.cpp
  support/parallel_rows.cpp
)
target_include_directories(phonglab_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(phonglab_core PRIVATE ${PHONGLAB_WARNINGS})
target_compile_definitions(phonglab_core PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
# Threads: ObjLoadJob (geometry/mesh_obj.hpp) loads an OBJ file on a thread of its own.
find_package(Threads REQUIRED)
target_link_libraries(phonglab_core PUBLIC glm::glm Threads::Threads PRIVATE PNG::PNG
  nlohmann_json::nlohmann_json)
# stb_image (Debian's libstb-dev: headers in /usr/include/stb, the implementations in -lstb).
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
target_link_libraries(phonglab_core PRIVATE PkgConfig::STB)
# The perceptual metrics' filter loops (imaging/flip.cpp, imaging/ssim.cpp) are plain
# multiply-adds over rows: GCC's -O2 cost model ("very cheap") leaves them scalar; its dynamic
# model vectorises them (LDR-FLIP at 1024x1024 measured by `phonglab bench --metrics`).
set_source_files_properties(imaging/flip.cpp imaging/ssim.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fvect-cost-model=dynamic>"
  SKIP_UNITY_BUILD_INCLUSION ON)
