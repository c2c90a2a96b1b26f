add_library(phonglab_presets STATIC
  preset_io.cpp
  preset_save.cpp
  preset_library.cpp
  preset_migration.cpp
  json_position_index.cpp
  mtl_reader.cpp
  mtl_rewrite.cpp
  obj_materials.cpp
  preset_export.cpp
  shot_metadata.cpp
)
target_compile_options(phonglab_presets PRIVATE ${PHONGLAB_WARNINGS})
# nlohmann_json is PUBLIC only so that tests (which check the schema and the migration step)
# can use it; the public header presets/preset_io.hpp does not include it.
target_link_libraries(phonglab_presets PUBLIC phonglab_core nlohmann_json::nlohmann_json)
# The built-in library, found without configuration: the source tree's presets/library.
target_compile_definitions(phonglab_presets PRIVATE
  PHONGLAB_VERSION="${PROJECT_VERSION}"
  PHONGLAB_PRESET_LIBRARY_DIR="${CMAKE_CURRENT_SOURCE_DIR}/library")

# Regenerates the classic materials of presets/library/ from the published table. A tool for
# maintainers, not built by default and not needed by CI (the JSON files are committed):
#   cmake --build build --target phonglab_make_classic_library
#   build/presets/phonglab_make_classic_library PATH/TO/classic-materials.tsv presets/library
add_executable(phonglab_make_classic_library EXCLUDE_FROM_ALL tools/make_classic_library.cpp)
target_compile_options(phonglab_make_classic_library PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_make_classic_library PRIVATE phonglab_presets)
