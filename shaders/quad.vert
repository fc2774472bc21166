// Horizontal quads in NED (seabed, sea surface, reference-depth plane): a unit square scaled and placed.
layout(location = 0) in vec2 a_corner;  // in [-1, 1]^2
uniform vec3 u_centre;                  // NED [m]
uniform float u_half_size;              // [m]
uniform mat4 u_view_projection;
out vec3 v_world;
void main() {
  v_world = u_centre + vec3(a_corner * u_half_size, 0.0);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
