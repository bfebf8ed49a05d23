#version 330 core
// A character's triangles, positioned per frame, textured by their rest positions.
//   uniforms:   u_screen  screen pixels -> clip space
//               u_scale, u_offset  the character's pixels -> screen pixels (p * u_scale + u_offset)
//               u_size  its picture's width and height, pixels
//   attributes: a_position (location 0)  vertex position this frame, the character's pixels
//               a_rest (location 1)      vertex position at rest, the character's pixels
uniform mat4 u_screen;
uniform vec2 u_scale;
uniform vec2 u_offset;
uniform vec2 u_size;
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_rest;
out vec2 v_uv;
void main() {
  v_uv = a_rest / u_size;
  gl_Position = u_screen * vec4(a_position * u_scale + u_offset, 0.0, 1.0);
}
