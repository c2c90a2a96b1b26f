# phonglab_ui: Dear ImGui panels and the editor's UI state. Never calls GL.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(phonglab_ui STATIC
  direction.cpp
  editor.cpp
  editor_files.cpp
  file_browser.cpp
  recovery.cpp
  history.cpp
  item_log.cpp
  layout.cpp
  panels.cpp
  preview_panel.cpp
)
target_compile_options(phonglab_ui PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_ui PUBLIC phonglab_core PkgConfig::IMGUI)
