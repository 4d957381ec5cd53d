#version 330 core
// The ground grid from gl_VertexID alone (no buffer): 2 * (2N + 1) lines, parallel to Z then to
// X, on the plane y = u_center.y. The centre snaps to the spacing so lines stay put in the world
// when the grid follows a character; every 5th line is brighter, the world X and Z axes tinted.

uniform mat4 u_view_projection;
uniform int u_lines;  // N, lines each way from the centre
uniform float u_spacing;
uniform vec3 u_center;
uniform vec3 u_minor;
uniform vec3 u_major;

out vec4 v_color;

void main() {
  int per_direction = 2 * u_lines + 1;
  int line = gl_VertexID / 2;
  bool along_z = line < per_direction;
  int k = (along_z ? line : line - per_direction) - u_lines;
  vec2 snapped = floor(u_center.xz / u_spacing + 0.5);
  float extent = float(u_lines) * u_spacing;
  float across = float(k) * u_spacing;
  float along = (gl_VertexID % 2 == 0) ? -extent : extent;
  vec2 origin = snapped * u_spacing;
  vec3 p = along_z ? vec3(origin.x + across, u_center.y, origin.y + along)
                   : vec3(origin.x + along, u_center.y, origin.y + across);
  int world_index = k + int(along_z ? snapped.x : snapped.y);
  vec3 color = (abs(world_index) % 5 == 0) ? u_major : u_minor;
  if (world_index == 0) color = along_z ? vec3(0.25, 0.35, 0.6) : vec3(0.6, 0.25, 0.25);
  v_color = vec4(color, 1.0);
  gl_Position = u_view_projection * vec4(p, 1.0);
}
