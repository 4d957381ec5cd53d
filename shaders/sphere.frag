#version 330 core
// lit.frag's lighting, plus for eyes a dark iris and a black pupil centred on the gaze
// (iris ~30 degrees around the gaze, as on a human eyeball, pupil ~13 degrees).

in vec3 v_normal;
in vec3 v_world_normal;
in vec4 v_color;
flat in vec3 v_gaze;

out vec4 frag_color;

void main() {
  vec3 base = v_color.rgb;
  if (dot(v_gaze, v_gaze) > 0.5) {
    float c = dot(normalize(v_world_normal), v_gaze);
    float iris = smoothstep(0.855, 0.875, c);   // cos 31 / cos 29 degrees
    float pupil = smoothstep(0.970, 0.978, c);  // cos 14 / cos 12 degrees
    base = mix(base, vec3(0.22, 0.13, 0.06), iris);
    base = mix(base, vec3(0.02, 0.02, 0.02), pupil);
  }
  vec3 n = normalize(v_normal);
  vec3 key = normalize(vec3(-0.35, 0.6, 0.75));
  vec3 fill = normalize(vec3(0.5, -0.4, 0.6));
  float diffuse = max(dot(n, key), 0.0) * 0.7 + max(dot(n, fill), 0.0) * 0.15;
  float highlight = pow(max(dot(n, normalize(key + vec3(0.0, 0.0, 1.0))), 0.0), 32.0) * 0.2;
  frag_color = vec4(base * (0.25 + diffuse) + vec3(highlight), v_color.a);
}
