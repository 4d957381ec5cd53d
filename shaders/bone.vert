#version 330 core
// A bone as a ray-traced capsule from i_a to i_b. Each instance is one quad (4 strip vertices
// from gl_VertexID, no vertex buffer) covering the capsule's image, and bone.frag intersects each
// pixel's view ray with the exact capsule. A capsule is the convex hull of its end spheres, so
// its image lies in the rectangle around their images (impostor.glsl).

in vec3 i_a;
in vec3 i_b;
in float i_radius;
in vec4 i_color;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_quad_depth;  // impostor.glsl's quad plane: a view depth past the near plane
uniform vec2 u_image_half;   // half the view's extent on the image plane z = -1

out vec3 v_position;  // view space, on the quad
flat out vec3 v_a;    // view space
flat out vec3 v_b;
flat out float v_radius;
flat out vec4 v_color;

vec3 sphere_disc(vec3 c, float r);
vec3 quad_corner(vec3 disc_a, vec3 disc_b, int id);

void main() {
  vec3 a = (u_view * vec4(i_a, 1.0)).xyz;
  vec3 b = (u_view * vec4(i_b, 1.0)).xyz;
  v_a = a;
  v_b = b;
  v_radius = i_radius;
  v_color = i_color;
  if (-a.z + i_radius < u_quad_depth && -b.z + i_radius < u_quad_depth) {
    gl_Position = vec4(0.0, 0.0, -2.0, 1.0);  // wholly behind the camera: clipped away
    v_position = vec3(0.0, 0.0, -1.0);
    return;
  }
  vec3 p = quad_corner(sphere_disc(a, i_radius), sphere_disc(b, i_radius), gl_VertexID);
  v_position = p;
  gl_Position = u_projection * vec4(p, 1.0);
}
