pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

add_executable(phonglab
  main.cpp
  render_command.cpp
  editor_app.cpp
  editor_script.cpp
  preset_files.cpp
  recovery.cpp
  preset_commands.cpp
  ab_compare.cpp
  diff_command.cpp
  bench_command.cpp
  bench_stability.cpp
  bench_specialisation.cpp
  user_dirs.cpp
  sanitizer_support.cpp
  fault_injection.cpp
)
target_compile_options(phonglab PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab PRIVATE phonglab_gl phonglab_presets phonglab_ui CLI11::CLI11
  nlohmann_json::nlohmann_json PkgConfig::GLFW ${CMAKE_DL_LIBS})
set_target_properties(phonglab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
