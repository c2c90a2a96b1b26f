pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

# phonglab_app: the commands (cli/), the editor's window and loop (editor/) and what they share.
# A library, so that tests link it; the executable is main.cpp alone.
add_library(phonglab_app STATIC
  cli/render_command.cpp
  cli/diff_command.cpp
  cli/preset_commands.cpp
  cli/preset_files.cpp
  cli/preset_names.cpp
  cli/info_command.cpp
  editor/editor_app.cpp
  editor/editor_session.cpp
  editor/editor_preview.cpp
  editor/editor_commands.cpp
  editor/disk_watch.cpp
  editor/render_problem.cpp
  editor/thumbnails.cpp
  editor/window_input.cpp
  editor/directory_listing.cpp
  editor/recent_files.cpp
  editor/window_settings.cpp
  editor/editor_script.cpp
  editor/recovery.cpp
  editor/ab_compare.cpp
  user_dirs.cpp
  sanitizer_support.cpp
  fault_injection.cpp
)
target_compile_options(phonglab_app PRIVATE ${PHONGLAB_WARNINGS})
target_compile_definitions(phonglab_app PRIVATE PHONGLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(phonglab_app PUBLIC phonglab_gl phonglab_presets phonglab_ui CLI11::CLI11
  nlohmann_json::nlohmann_json PkgConfig::GLFW ${CMAKE_DL_LIBS})

add_executable(phonglab main.cpp)
target_compile_options(phonglab PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab PRIVATE phonglab_app phonglab_bench)
set_target_properties(phonglab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
