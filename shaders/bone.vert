#version 330 core
// A bone as a capsule from i_a to i_b: the unit capsule's vertex is an offset (in radius units,
// also the normal) from the end point that a_offset_end.w selects, in a frame whose z is the bone.

in vec4 a_offset_end;
in vec3 i_a;
in vec3 i_b;
in float i_radius;
in vec4 i_color;

uniform mat4 u_view;
uniform mat4 u_projection;

out vec3 v_normal;
out vec4 v_color;

void main() {
  vec3 axis = i_b - i_a;
  float len = length(axis);
  vec3 w = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
  vec3 helper = abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = normalize(cross(helper, w));
  vec3 v = cross(w, u);
  vec3 normal = u * a_offset_end.x + v * a_offset_end.y + w * a_offset_end.z;
  vec3 world = mix(i_a, i_b, a_offset_end.w) + normal * i_radius;
  vec4 view = u_view * vec4(world, 1.0);
  v_normal = mat3(u_view) * normal;
  v_color = i_color;
  gl_Position = u_projection * view;
}
