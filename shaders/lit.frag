#version 330 core
// Shaded surfaces (bones, joints, environment spheres): a key light from the upper left of the
// viewer, a dim fill from below, ambient and a small highlight, all in view space so the figure
// reads the same from every orbit angle.

in vec3 v_normal;  // view space
in vec4 v_color;

out vec4 frag_color;

void main() {
  vec3 n = normalize(v_normal);
  vec3 key = normalize(vec3(-0.35, 0.6, 0.75));
  vec3 fill = normalize(vec3(0.5, -0.4, 0.6));
  float diffuse = max(dot(n, key), 0.0) * 0.7 + max(dot(n, fill), 0.0) * 0.15;
  float highlight = pow(max(dot(n, normalize(key + vec3(0.0, 0.0, 1.0))), 0.0), 32.0) * 0.2;
  frag_color = vec4(v_color.rgb * (0.25 + diffuse) + vec3(highlight), v_color.a);
}
