// Shared lighting, appended after each lit fragment shader's own source (which declares
// `vec3 shade(vec3 base, vec3 normal);`): a key light from the viewer's upper left, a dim fill
// from the lower right, ambient and a small highlight, all in view space so a figure reads the
// same from every orbit angle.

// `normal` must be unit length (the impostors compute it exactly). Costs matter here: llvmpipe
// runs this per pixel on the CPU, so the highlight is x^32 by squaring, not pow().
const vec3 kKey = vec3(-0.3423812, 0.5869392, 0.7336740);   // normalize(-0.35, 0.6, 0.75)
const vec3 kFill = vec3(0.5698029, -0.4558423, 0.6837635);  // normalize(0.5, -0.4, 0.6)
const vec3 kHalf = vec3(-0.1838701, 0.3152059, 0.9310408); // normalize(kKey + (0, 0, 1))

vec3 shade(vec3 base, vec3 n) {
  float diffuse = max(dot(n, kKey), 0.0) * 0.7 + max(dot(n, kFill), 0.0) * 0.15;
  float h = max(dot(n, kHalf), 0.0);
  h *= h;
  h *= h;
  h *= h;
  h *= h;
  h *= h;
  return base * (0.25 + diffuse) + vec3(h * 0.2);
}

// Window depth of a view-space point, for impostors that write gl_FragDepth: only the clip z and
// w rows of the projection are needed.
float view_depth(mat4 projection, vec3 p) {
  float z = projection[0][2] * p.x + projection[1][2] * p.y + projection[2][2] * p.z +
            projection[3][2];
  float w = projection[0][3] * p.x + projection[1][3] * p.y + projection[2][3] * p.z +
            projection[3][3];
  return z / w * 0.5 + 0.5;
}
