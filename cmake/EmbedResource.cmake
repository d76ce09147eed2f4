# Script mode (cmake -DINPUT=file -DOUTPUT=file.cpp -DSYMBOL=name -DLABEL=text -P EmbedResource.cmake):
# writes a .cpp that defines `std::string_view hairdig::embedded::SYMBOL()` returning the bytes of
# INPUT, so a resource (JSON under resources/) is compiled into the binary and no path is looked up
# at run time. The output is rewritten only when its content changes.
foreach(_v INPUT OUTPUT SYMBOL LABEL)
  if(NOT DEFINED ${_v})
    message(FATAL_ERROR "EmbedResource.cmake: ${_v} is not set")
  endif()
endforeach()
file(READ "${INPUT}" _hex HEX)
string(LENGTH "${_hex}" _hexlen)
math(EXPR _size "${_hexlen} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," _bytes "${_hex}")
set(_text "// Generated from ${LABEL} by cmake/EmbedResource.cmake at build time; do not edit.
#include <string_view>

namespace hairdig::embedded {
namespace {
const char kBytes[] = {
    ${_bytes}'\\0'};
}  // namespace
std::string_view ${SYMBOL}() { return std::string_view(kBytes, ${_size}); }
}  // namespace hairdig::embedded
")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" _old)
  if(_old STREQUAL _text)
    return()
  endif()
endif()
file(WRITE "${OUTPUT}" "${_text}")
