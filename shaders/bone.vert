#version 330 core
// A bone as a ray-traced capsule from i_a to i_b: each instance draws the back faces of the
// capsule's bounding box (8 corners, numbered by gl_VertexID, indexed by the renderer's 36 box
// indices) and bone.frag intersects the view ray with the exact capsule. Back faces, so the
// camera may be inside the box.

in vec3 i_a;
in vec3 i_b;
in float i_radius;
in vec4 i_color;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform vec3 u_eye;  // world position of the camera

out vec3 v_position;  // view space, on the box
flat out vec3 v_a;    // view space
flat out vec3 v_b;
flat out float v_radius;
flat out vec4 v_color;

void main() {
  vec3 axis = i_b - i_a;
  float len = length(axis);
  vec3 w = len > 1e-6 ? axis / len : vec3(0.0, 1.0, 0.0);
  // Turn the box about the bone so a face looks at the camera: its outline is then about 2r
  // wide instead of up to 2.8r, and llvmpipe shades fewer discarded pixels.
  vec3 to_bone = 0.5 * (i_a + i_b) - u_eye;
  vec3 across = cross(to_bone, w);
  float across_length = length(across);
  vec3 helper = abs(w.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  vec3 u = across_length > 1e-6 * length(to_bone) ? across / across_length
                                                  : normalize(cross(helper, w));
  vec3 v = cross(w, u);  // (u, v, w) right-handed, so the winding survives
  int corner = gl_VertexID;  // bits: x, y, z of the unit cube corner
  vec3 c = vec3(float(corner & 1), float((corner >> 1) & 1), float((corner >> 2) & 1)) * 2.0 - 1.0;
  vec3 world = mix(i_a - w * i_radius, i_b + w * i_radius, c.z * 0.5 + 0.5) +
               (u * c.x + v * c.y) * i_radius;
  vec4 view = u_view * vec4(world, 1.0);
  v_position = view.xyz;
  v_a = (u_view * vec4(i_a, 1.0)).xyz;
  v_b = (u_view * vec4(i_b, 1.0)).xyz;
  v_radius = i_radius;
  v_color = i_color;
  gl_Position = u_projection * view;
}
