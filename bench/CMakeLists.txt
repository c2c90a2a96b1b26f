# Benchmark fixtures (not tests: run by hand, numbers quoted in README and notes).
add_executable(phonglab_minimal_osmesa minimal_osmesa.cpp)
target_compile_options(phonglab_minimal_osmesa PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_minimal_osmesa PRIVATE phonglab_gl PkgConfig::OSMESA)

add_executable(phonglab_jit_placement_probe jit_placement_probe.cpp)
target_compile_options(phonglab_jit_placement_probe PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_jit_placement_probe PRIVATE phonglab_gl)
