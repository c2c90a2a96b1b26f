add_executable(phonglab main.cpp render_command.cpp)
target_compile_options(phonglab PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab PRIVATE phonglab_gl phonglab_presets CLI11::CLI11)
set_target_properties(phonglab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
