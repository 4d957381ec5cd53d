// Shared by the impostor vertex shaders (bone.vert, sphere.vert), appended after each one's own
// source: the screen-covering quad of spheres and capsules.
//
// Each quad lies in the view-space plane z = -u_quad_depth (just beyond the near plane, parallel
// to the image), so the interpolated view position is exactly the view ray through each pixel
// and the fragment shader can intersect it with the true surface.
//
// The including shader declares (sources are concatenated, its own first):
//   uniform float u_quad_depth;  // a view depth between the near and far planes
//   uniform vec2 u_image_half;   // half the view's extent on the image plane z = -1

// The disc on the image plane (x / depth, y / depth) containing the image of the sphere
// (c, r), c in view space: the image is an ellipse centred at c.xy z / (z^2 - r^2), z = -c.z,
// with semi-axes r sqrt(|c|^2 - r^2) / (z^2 - r^2) (radial, the larger) and r / sqrt(z^2 - r^2).
// Returns (centre, radius), the radius 1% generous; radius < 0 when the sphere reaches the
// quad plane (its image is then unbounded).
vec3 sphere_disc(vec3 c, float r) {
  float z = -c.z;
  if (z - r < u_quad_depth) return vec3(0.0, 0.0, -1.0);
  float k = z * z - r * r;
  return vec3(c.xy * (z / k), 1.01 * r * sqrt(dot(c, c) - r * r) / k);
}

// Corner `id` (0..3, triangle-strip order) of the rectangle around both discs, aligned with the
// line between their centres (either disc may be larger, and either may lie further along: a
// capsule seen end-on has its nearer end's disc around the farther one). A disc with a negative
// radius makes it the whole view. Returns the view-space corner.
vec3 quad_corner(vec3 disc_a, vec3 disc_b, int id) {
  vec2 pick = vec2(float(id >> 1), float(id & 1));
  vec2 image;
  if (disc_a.z < 0.0 || disc_b.z < 0.0) {
    image = (pick * 2.0 - 1.0) * u_image_half * 1.01;
  } else {
    vec2 along = disc_b.xy - disc_a.xy;
    float len = length(along);
    vec2 e = len > 1e-9 ? along / len : vec2(1.0, 0.0);
    vec2 n = vec2(-e.y, e.x);
    vec2 ea = vec2(dot(disc_a.xy, e), dot(disc_a.xy, n));
    vec2 eb = vec2(dot(disc_b.xy, e), dot(disc_b.xy, n));
    vec2 lo = min(ea - disc_a.z, eb - disc_b.z);
    vec2 hi = max(ea + disc_a.z, eb + disc_b.z);
    vec2 at = mix(lo, hi, pick);
    image = e * at.x + n * at.y;
  }
  return vec3(image * u_quad_depth, -u_quad_depth);
}
