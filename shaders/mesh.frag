#version 330 core
// The character's picture, or (u_wire) a flat colour for the wireframe pass.
//   uniforms: u_picture  its BGRA drawing, the rows top first
//             u_wire     1 for the wireframe pass
//             u_colour   the wireframe's colour
uniform sampler2D u_picture;
uniform int u_wire;
uniform vec4 u_colour;
in vec2 v_uv;
out vec4 colour;
void main() {
  if (u_wire == 1) {
    colour = u_colour;
    return;
  }
  vec4 c = texture(u_picture, v_uv);
  // Off the drawing the picture is transparent; the triangle still covers the outline's anti-aliased rim.
  colour = vec4(mix(vec3(1.0), c.rgb, c.a), 1.0);
}
