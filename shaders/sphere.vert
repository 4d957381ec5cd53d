#version 330 core
// Ray-traced spheres (joints, objects, the fixation ball) and eyeballs: each instance is one
// camera-facing quad (4 strip vertices from gl_VertexID) just covering the sphere's outline, and
// sphere.frag intersects the view ray with the exact sphere. Eyes also pass their gaze.

in vec3 i_center;
in float i_radius;
in vec4 i_color;
in vec3 i_gaze;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform int u_eyes;  // 1: instances are eyes (white, pupil along i_gaze), 0: i_color spheres

out vec3 v_position;  // view space, on the quad
flat out vec3 v_center;
flat out float v_radius;
flat out vec4 v_color;
flat out vec3 v_gaze;  // view space; zero for plain spheres

void main() {
  vec3 c = (u_view * vec4(i_center, 1.0)).xyz;
  float d = length(c);
  v_center = c;
  v_radius = i_radius;
  v_color = u_eyes == 1 ? vec4(0.95, 0.95, 0.93, 1.0) : i_color;
  float gaze_length = length(i_gaze);
  v_gaze = u_eyes == 1 && gaze_length > 1e-6 ? mat3(u_view) * (i_gaze / gaze_length) : vec3(0.0);
  if (d <= i_radius * 1.0001) {
    gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // the camera is inside: draw nothing
    v_position = vec3(0.0);
    return;
  }
  // The quad faces the eye and sits at the centre; the cone of rays touching the sphere cuts
  // that plane in a circle of radius r d / sqrt(d^2 - r^2).
  vec3 n = c / d;
  vec3 helper = abs(n.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, n));
  vec3 v = cross(n, u);
  float half_size = i_radius * d / sqrt(d * d - i_radius * i_radius);
  vec2 corner = vec2(float(gl_VertexID & 1), float(gl_VertexID >> 1)) * 2.0 - 1.0;
  vec3 p = c + (u * corner.x + v * corner.y) * half_size;
  v_position = p;
  gl_Position = u_projection * vec4(p, 1.0);
}
