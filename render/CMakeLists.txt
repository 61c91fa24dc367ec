# Shaders embedded into a generated header at build time.
set(SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders.h)
file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
add_custom_command(
  OUTPUT ${SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders -DOUTPUT=${SHADER_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${SHADER_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders")

# Drawing of surface snapshots: GL through a loaded function table, no GLFW, no ImGui.
add_library(render STATIC
  colormap.cpp gl_api.cpp orbit_camera.cpp surface_renderer.cpp text_quads.cpp view_annotations.cpp
  ${SHADER_HEADER})
target_include_directories(render PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(render SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(render PUBLIC sulci_common Eigen3::Eigen PRIVATE sulci_warnings)

# The headless GL context (OSMesa), kept apart so a windowed program need not load it.
add_library(render_offscreen STATIC offscreen_context.cpp)
target_link_libraries(render_offscreen PUBLIC render PRIVATE PkgConfig::OSMESA sulci_warnings)
