#version 330 core
// Colormap lookup with diffuse light normalised so that a flat, level
// surface shows the colormap's colour exactly; slopes and the cavity term
// (depth below the mean surface) darken the walls and floors of sulci.
in vec3 v_normal;
in float v_value;
in float v_cavity;

uniform sampler2D u_colormap;
uniform vec2 u_range;      // value at the bottom and top of the colormap
uniform vec3 u_light;      // unit vector towards the light
uniform float u_ambient;
uniform bool u_neutral;    // a field not defined here (contact on the cut sides): grey

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal);
  if (!gl_FrontFacing) n = -n;
  float span = u_range.y - u_range.x;
  float t = span > 0.0 ? clamp((v_value - u_range.x) / span, 0.0, 1.0) : 0.5;
  vec3 base = u_neutral ? vec3(0.55) : texture(u_colormap, vec2(t, 0.5)).rgb;
  float diffuse = max(dot(n, u_light), 0.0);
  float level = u_ambient + (1.0 - u_ambient) * u_light.z;
  float shade = min((u_ambient + (1.0 - u_ambient) * diffuse) / level, 1.15) * v_cavity;
  frag_color = vec4(base * shade, 1.0);
}
