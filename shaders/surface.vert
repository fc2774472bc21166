// The calm sea surface, one level quad. The ripples' phases are affine in x and y, so interpolating them
// from the corners is exact and spares the pixels the arithmetic; the fog is not (platform.md pitfall 7)
// and stays per pixel, as a level grid's ~1 us of set-up per triangle cost more than it saved here.
layout(location = 0) in vec2 a_corner;  // in [-1, 1]^2
uniform vec3 u_centre;                  // NED [m]
uniform float u_half_size;              // [m]
uniform mat4 u_view_projection;
out vec3 v_world;
out vec3 v_ripple_phase;  // ripple_phases
void main() {
  v_world = u_centre + vec3(a_corner * u_half_size, 0.0);
  v_ripple_phase = ripple_phases(v_world);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
