#version 330 core
// Flat colours, or the colormap where a_uv.y >= 0 (the colour bar strip).
in vec4 v_color;
in vec2 v_uv;

uniform sampler2D u_colormap;

out vec4 frag_color;

void main() {
  if (v_uv.y >= 0.0)
    frag_color = vec4(texture(u_colormap, vec2(v_uv.x, 0.5)).rgb, 1.0);
  else
    frag_color = v_color;
}
