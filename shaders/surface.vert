#version 330 core
// Surface vertices: position, normal, colour-field value and cavity shading.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in float a_value;
layout(location = 3) in float a_cavity;

uniform mat4 u_view_projection;
uniform vec2 u_tile_offset;

out vec3 v_normal;
out float v_value;
out float v_cavity;

void main() {
  vec3 p = a_position + vec3(u_tile_offset, 0.0);
  v_normal = a_normal;
  v_value = a_value;
  v_cavity = a_cavity;
  gl_Position = u_view_projection * vec4(p, 1.0);
}
