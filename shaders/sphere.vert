#version 330 core
// Instanced spheres (joints, objects, the fixation ball) and eyeballs; eyes also pass their gaze
// so the fragment shader can paint the iris and pupil around it.

in vec3 a_position;  // unit sphere; also the normal
in vec3 i_center;
in float i_radius;
in vec4 i_color;
in vec3 i_gaze;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform int u_eyes;  // 1: instances are eyes (white, pupil along i_gaze), 0: i_color spheres

out vec3 v_normal;
out vec3 v_world_normal;
out vec4 v_color;
flat out vec3 v_gaze;

void main() {
  vec3 world = i_center + a_position * i_radius;
  v_normal = mat3(u_view) * a_position;
  v_world_normal = a_position;
  v_color = u_eyes == 1 ? vec4(0.95, 0.95, 0.93, 1.0) : i_color;
  float gaze_length = length(i_gaze);
  v_gaze = u_eyes == 1 && gaze_length > 1e-6 ? i_gaze / gaze_length : vec3(0.0);
  gl_Position = u_projection * (u_view * vec4(world, 1.0));
}
