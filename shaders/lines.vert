#version 330 core
// Skeletons and correspondence lines, already in screen pixels.
//   uniforms:   u_screen  screen pixels -> clip space
//   attributes: a_position (location 0)  screen pixels
//               a_colour (location 1)    RGBA, 0 to 1
uniform mat4 u_screen;
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec4 a_colour;
out vec4 v_colour;
void main() {
  v_colour = a_colour;
  gl_Position = u_screen * vec4(a_position, 0.0, 1.0);
}
