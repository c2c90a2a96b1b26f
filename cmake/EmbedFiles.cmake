# phonglab_embed_files(TARGET NAMESPACE FILE...): compiles files (shaders) into the binary at
# build time. Each file becomes `extern const std::string_view <namespace>::<name>` where name
# is the file name with '.' replaced by '_' (phong.frag -> phong_frag). Editing a file
# regenerates its source.
set(_PHONGLAB_EMBED_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_file.cmake)

function(phonglab_embed_files target namespace)
  set(_header_decls "")
  foreach(_file ${ARGN})
    get_filename_component(_abs ${_file} ABSOLUTE)
    get_filename_component(_name ${_file} NAME)
    string(MAKE_C_IDENTIFIER ${_name} _symbol)
    set(_out ${CMAKE_CURRENT_BINARY_DIR}/embedded/${_symbol}.cpp)
    add_custom_command(
      OUTPUT ${_out}
      COMMAND ${CMAKE_COMMAND} -DINPUT=${_abs} -DOUTPUT=${_out} -DSYMBOL=${_symbol}
              -DNAMESPACE=${namespace} -P ${_PHONGLAB_EMBED_SCRIPT}
      DEPENDS ${_abs} ${_PHONGLAB_EMBED_SCRIPT}
      COMMENT "Embedding ${_name}")
    target_sources(${target} PRIVATE ${_out})
    string(APPEND _header_decls "extern const std::string_view ${_symbol};\n")
  endforeach()
  set(_header ${CMAKE_CURRENT_BINARY_DIR}/embedded/${namespace}.hpp)
  file(WRITE ${_header}.in
       "#pragma once\n#include <string_view>\nnamespace ${namespace} {\n${_header_decls}}\n")
  configure_file(${_header}.in ${_header} COPYONLY)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/embedded)
endfunction()
