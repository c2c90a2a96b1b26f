# Generates the OpenGL 3.3 core loader (plus GL_KHR_debug) at configure time with Debian's
# python3-glad, offline (--reproducible uses the specification packaged with glad).
set(PHONGLAB_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)

set(_glad_python "")
foreach(_candidate ${PHONGLAB_PYTHON} /usr/bin/python3 python3)
  find_program(_glad_python_path NAMES ${_candidate} NO_CACHE)
  if(_glad_python_path)
    execute_process(COMMAND ${_glad_python_path} -c "import glad"
                    RESULT_VARIABLE _glad_import OUTPUT_QUIET ERROR_QUIET)
    if(_glad_import EQUAL 0)
      set(_glad_python ${_glad_python_path})
      break()
    endif()
  endif()
  unset(_glad_python_path)
endforeach()
if(NOT _glad_python)
  message(FATAL_ERROR "No python3 with the glad module found: install python3-glad "
                      "(scripts/install-deps.sh) or set PHONGLAB_PYTHON.")
endif()

set(_glad_stamp ${PHONGLAB_GLAD_DIR}/src/gl.c)
if(NOT EXISTS ${_glad_stamp})
  message(STATUS "Generating GL loader with ${_glad_python} -m glad")
  execute_process(
    COMMAND ${_glad_python} -m glad --quiet --api gl:core=3.3 --extensions GL_KHR_debug
            --out-path ${PHONGLAB_GLAD_DIR} --reproducible c
    RESULT_VARIABLE _glad_result
    OUTPUT_VARIABLE _glad_output ERROR_VARIABLE _glad_output)
  if(NOT _glad_result EQUAL 0 OR NOT EXISTS ${_glad_stamp})
    message(FATAL_ERROR "glad failed (${_glad_result}):\n${_glad_output}")
  endif()
endif()

add_library(phonglab_glad STATIC ${PHONGLAB_GLAD_DIR}/src/gl.c)
target_include_directories(phonglab_glad SYSTEM PUBLIC ${PHONGLAB_GLAD_DIR}/include)
set_target_properties(phonglab_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
