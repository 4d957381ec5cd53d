#version 330 core
// Instanced lines of constant pixel width: each instance is a quad (4 strip vertices from
// gl_VertexID) around the segment i_a..i_b on screen. The segment is first clipped to the near
// plane so an end point behind the camera cannot flip the quad.

in vec3 i_a;
in vec3 i_b;
in vec4 i_color;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec2 u_viewport;  // pixels
uniform float u_width;    // pixels
uniform float u_near;

out vec4 v_color;

void main() {
  v_color = i_color;
  vec4 a = u_view * vec4(i_a, 1.0);
  vec4 b = u_view * vec4(i_b, 1.0);
  float limit = -u_near * 1.001;
  if (a.z > limit && b.z > limit) {
    gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // wholly behind the camera: clipped away
    return;
  }
  if (a.z > limit) a = mix(a, b, (limit - a.z) / (b.z - a.z));
  if (b.z > limit) b = mix(b, a, (limit - b.z) / (a.z - b.z));
  vec4 clip_a = u_projection * a;
  vec4 clip_b = u_projection * b;
  vec2 screen_a = clip_a.xy / clip_a.w * u_viewport * 0.5;
  vec2 screen_b = clip_b.xy / clip_b.w * u_viewport * 0.5;
  vec2 along = screen_b - screen_a;
  float len = length(along);
  vec2 dir = len > 1e-4 ? along / len : vec2(1.0, 0.0);
  vec2 side = vec2(-dir.y, dir.x);
  int corner = gl_VertexID;
  vec4 clip = (corner >> 1) == 0 ? clip_a : clip_b;
  float sign_side = (corner & 1) == 0 ? -1.0 : 1.0;
  clip.xy += side * sign_side * u_width / u_viewport * clip.w;
  gl_Position = clip;
}
