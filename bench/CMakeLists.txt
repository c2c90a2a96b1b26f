# phonglab_bench: `phonglab bench` (bench_command, with its stability and specialisation
# modes), the built-in benchmark scenes and the reports (tables, CSV, the SVG plot).
add_library(phonglab_bench STATIC
  bench_report.cpp
  bench_scenes.cpp
  bench_command.cpp
  bench_stability.cpp
  bench_specialisation.cpp
  bench_obj.cpp
  bench_budget.cpp
  bench_metrics.cpp
  bench_rect.cpp
)
target_compile_options(phonglab_bench PRIVATE ${PHONGLAB_WARNINGS})
# Where bench --budget finds its OBJ (bench/data): the source tree's.
target_compile_definitions(phonglab_bench PRIVATE PHONGLAB_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# tinyobjloader: the reader --obj-materials times phonglab's OBJ loading against.
target_link_libraries(phonglab_bench PUBLIC phonglab_gl phonglab_presets CLI11::CLI11 PRIVATE tinyobjloader::tinyobjloader)

# Probes (not tests: run by hand, numbers quoted in README and notes).
if(PHONGLAB_HAVE_OSMESA)
  add_executable(phonglab_minimal_osmesa probes/minimal_osmesa.cpp)
  target_compile_options(phonglab_minimal_osmesa PRIVATE ${PHONGLAB_WARNINGS})
  target_link_libraries(phonglab_minimal_osmesa PRIVATE phonglab_gl PkgConfig::OSMESA)
endif()

add_executable(phonglab_jit_placement_probe probes/jit_placement_probe.cpp)
target_compile_options(phonglab_jit_placement_probe PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_jit_placement_probe PRIVATE phonglab_bench)

add_executable(phonglab_error_map_probe probes/error_map_probe.cpp)
target_compile_options(phonglab_error_map_probe PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_error_map_probe PRIVATE phonglab_bench)

add_executable(phonglab_levels_probe probes/levels_probe.cpp)
target_compile_options(phonglab_levels_probe PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_levels_probe PRIVATE phonglab_bench)
