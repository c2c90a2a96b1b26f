# cmake -DINPUT= -DOUTPUT= -DSYMBOL= -DNAMESPACE= -P embed_file.cmake
# Each array is named for its symbol, so that files compiled together (a unity build) do not clash.
file(READ ${INPUT} _hex HEX)
string(LENGTH "${_hex}" _hex_length)
math(EXPR _size "${_hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," _bytes "${_hex}")
string(REGEX REPLACE "(('\\\\x[0-9a-f][0-9a-f]',){16})" "\\1\n" _bytes "${_bytes}")
file(WRITE ${OUTPUT}.tmp
     "// Generated from ${INPUT}; do not edit.\n#include <string_view>\n"
     "namespace ${NAMESPACE} {\nnamespace {\nconstexpr char ${SYMBOL}_data[] = {\n${_bytes}'\\0'};\n}\n"
     "extern const std::string_view ${SYMBOL};\n"
     "const std::string_view ${SYMBOL}{${SYMBOL}_data, ${_size}};\n}\n")
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
