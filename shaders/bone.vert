#version 330 core
// A bone as a ray-traced capsule from i_a to i_b. Each instance is one quad (4 strip vertices
// from gl_VertexID, no vertex buffer) that covers the capsule's outline on screen, and bone.frag
// intersects each pixel's view ray with the exact capsule.
//
// The outline: a capsule is the convex hull of its two end spheres, so its image is the hull of
// their images, ellipses that lie inside discs computed in closed form (see end_disc). The quad
// is the rectangle around both discs, lying in the plane z = -u_quad_depth of view space, so that
// the interpolated v_position is exactly the view ray through each pixel.

in vec3 i_a;
in vec3 i_b;
in float i_radius;
in vec4 i_color;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_quad_depth;  // a view depth between the near and far planes
uniform vec2 u_image_half;   // half the view's extent on the image plane z = -1

out vec3 v_position;  // view space, on the quad
flat out vec3 v_a;    // view space
flat out vec3 v_b;
flat out float v_radius;
flat out vec4 v_color;

// The disc on the image plane (x / depth, y / depth) containing the image of the sphere
// (c, r), c in view space: the image is an ellipse centred at c.xy z / (z^2 - r^2), z = -c.z,
// with semi-axes r sqrt(|c|^2 - r^2) / (z^2 - r^2) (radial, the larger) and r / sqrt(z^2 - r^2).
// Returns (centre, radius); radius < 0 when the sphere reaches behind the near plane.
vec3 end_disc(vec3 c, float r) {
  float z = -c.z;
  if (z - r < u_quad_depth) return vec3(0.0, 0.0, -1.0);
  float k = z * z - r * r;
  return vec3(c.xy * (z / k), r * sqrt(dot(c, c) - r * r) / k);
}

void main() {
  vec3 a = (u_view * vec4(i_a, 1.0)).xyz;
  vec3 b = (u_view * vec4(i_b, 1.0)).xyz;
  v_a = a;
  v_b = b;
  v_radius = i_radius;
  v_color = i_color;
  vec2 corner = vec2(float(gl_VertexID >> 1), float(gl_VertexID & 1) * 2.0 - 1.0);
  vec2 image;
  if (-a.z + i_radius < u_quad_depth && -b.z + i_radius < u_quad_depth) {
    gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // wholly behind the camera: clipped away
    v_position = vec3(0.0, 0.0, -1.0);
    return;
  }
  vec3 disc_a = end_disc(a, i_radius);
  vec3 disc_b = end_disc(b, i_radius);
  if (disc_a.z < 0.0 || disc_b.z < 0.0) {
    // An end reaches the camera: its image is unbounded, so cover the whole view.
    image = vec2(corner.x * 2.0 - 1.0, corner.y) * u_image_half * 1.01;
  } else {
    // The rectangle, aligned with the bone's image, around both discs (either may be larger,
    // and either may lie further along: seen end-on, the nearer disc surrounds the farther).
    vec2 along = disc_b.xy - disc_a.xy;
    float len = length(along);
    vec2 e = len > 1e-9 ? along / len : vec2(1.0, 0.0);
    vec2 n = vec2(-e.y, e.x);
    float ra = disc_a.z * 1.01;
    float rb = disc_b.z * 1.01;
    vec2 ea = vec2(dot(disc_a.xy, e), dot(disc_a.xy, n));
    vec2 eb = vec2(dot(disc_b.xy, e), dot(disc_b.xy, n));
    vec2 lo = min(ea - ra, eb - rb);
    vec2 hi = max(ea + ra, eb + rb);
    vec2 pick = mix(lo, hi, vec2(corner.x, corner.y * 0.5 + 0.5));
    image = e * pick.x + n * pick.y;
  }
  vec3 p = vec3(image * u_quad_depth, -u_quad_depth);
  v_position = p;
  gl_Position = u_projection * vec4(p, 1.0);
}
