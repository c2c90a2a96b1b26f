add_library(phonglab_presets STATIC preset_io.cpp)
target_compile_options(phonglab_presets PRIVATE ${PHONGLAB_WARNINGS})
target_link_libraries(phonglab_presets PUBLIC phonglab_core PRIVATE nlohmann_json::nlohmann_json)
