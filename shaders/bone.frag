#version 330 core
// Ray-capsule intersection in view space (the eye at the origin), after Inigo Quilez's
// capsule intersector; pixels the capsule does not cover are discarded.

in vec3 v_position;
flat in vec3 v_a;
flat in vec3 v_b;
flat in float v_radius;
flat in vec4 v_color;

uniform mat4 u_projection;

out vec4 frag_color;

vec3 shade(vec3 base, vec3 normal);
float view_depth(mat4 projection, vec3 view_position);

// Distance along unit ray `rd` from the origin to the sphere (centre, r); -1 when missed.
float hit_sphere(vec3 rd, vec3 centre, float r) {
  float b = dot(rd, centre);
  float h = b * b - dot(centre, centre) + r * r;
  return h < 0.0 ? -1.0 : b - sqrt(h);
}

void main() {
  vec3 rd = normalize(v_position);
  vec3 ba = v_b - v_a;
  vec3 oa = -v_a;
  float baba = dot(ba, ba);
  float t = -1.0;
  if (baba < 1e-10) {
    t = hit_sphere(rd, v_a, v_radius);
  } else {
    float bard = dot(ba, rd);
    float baoa = dot(ba, oa);
    float rdoa = dot(rd, oa);
    float a = baba - bard * bard;
    float b = baba * rdoa - baoa * bard;
    float c = baba * dot(oa, oa) - baoa * baoa - v_radius * v_radius * baba;
    float h = b * b - a * c;
    if (h >= 0.0 && a > 1e-12) {
      t = (-b - sqrt(h)) / a;
      float y = baoa + t * bard;
      if (y <= 0.0) t = hit_sphere(rd, v_a, v_radius);
      else if (y >= baba) t = hit_sphere(rd, v_b, v_radius);
    } else if (a <= 1e-12) {
      // Looking straight along the bone: the nearer cap is what shows.
      t = hit_sphere(rd, dot(v_a, v_a) < dot(v_b, v_b) ? v_a : v_b, v_radius);
    }
  }
  if (t <= 0.0) discard;
  vec3 p = rd * t;
  float along = baba < 1e-10 ? 0.0 : clamp(dot(p - v_a, ba) / baba, 0.0, 1.0);
  vec3 normal = (p - v_a - ba * along) / v_radius;
  frag_color = vec4(shade(v_color.rgb, normal), v_color.a);
  gl_FragDepth = view_depth(u_projection, p);
}
