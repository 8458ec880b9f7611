# Compiles a text file into a C++ function returning it, so that a program carries it without a
# data file at run time (the 3-D view's page, runtime/experiments/view_page.html):
#   cmake -DINPUT=FILE -DOUTPUT=FILE.cpp -DHEADER=INCLUDE -DNAMESPACE=NS -DFUNCTION=NAME
#         -P embed_text.cmake
# writes FILE.cpp defining `std::string_view NS::NAME()` (declared in HEADER) as the bytes of FILE,
# written as a character array (a raw string literal would need a delimiter the text never holds).
foreach(variable INPUT OUTPUT HEADER NAMESPACE FUNCTION)
  if(NOT DEFINED ${variable})
    message(FATAL_ERROR "embed_text.cmake: -D${variable}=... is required")
  endif()
endforeach()
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" digits)
math(EXPR size "${digits} / 2")
# Sixteen bytes a line (CMake's regular expressions have no {16}).
string(REPEAT "[0-9a-f][0-9a-f]" 16 line)
string(REGEX REPLACE "(${line})" "\\1\n" hex "${hex}")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
string(REPLACE "\n" "\n    " bytes "${bytes}")
get_filename_component(name "${INPUT}" NAME)
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${name} by cmake/embed_text.cmake; do not edit.\n"
  "#include \"${HEADER}\"\n\n"
  "namespace ${NAMESPACE} {\n\n"
  "std::string_view ${FUNCTION}() {\n"
  "  static const char text[] = {\n    ${bytes}0};\n"
  "  return {text, ${size}};\n"
  "}\n\n"
  "}  // namespace ${NAMESPACE}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
