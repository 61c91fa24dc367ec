# Writes a header that holds every shader in shaders/ as a string constant,
# so the binary reads nothing from disk at run time.
file(GLOB shader_files "${SHADER_DIR}/*.vert" "${SHADER_DIR}/*.frag")
list(SORT shader_files)
set(out "// Generated from shaders/ at build time; do not edit.\n#pragma once\nnamespace sulci::shaders {\n")
foreach(f ${shader_files})
  get_filename_component(name "${f}" NAME)
  string(REPLACE "." "_" id "${name}")
  file(READ "${f}" text)
  string(APPEND out "inline constexpr const char* ${id} = R\"GLSL(${text})GLSL\";\n")
endforeach()
string(APPEND out "}  // namespace sulci::shaders\n")
file(WRITE "${OUTPUT}.tmp" "${out}")
execute_process(COMMAND ${CMAKE_COMMAND} -E copy_if_different "${OUTPUT}.tmp" "${OUTPUT}")
