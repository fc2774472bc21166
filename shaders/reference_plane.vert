// The reference sheet, a level grid (engine/render/level_grid.hpp) whose tint fades with the distance
// from the camera. The fade is smooth over the grid's cells, so it is computed per vertex: the sheet
// covers many pixels and each one already costs a blend.
layout(location = 0) in vec2 a_corner;  // in [-1, 1]^2
uniform vec3 u_centre;                  // NED [m]
uniform float u_half_size;              // [m]
uniform mat4 u_view_projection;
out float v_fade;
void main() {
  vec3 world = u_centre + vec3(a_corner * u_half_size, 0.0);
  v_fade = exp(-0.045 * length(world - u_camera_pos));
  gl_Position = u_view_projection * vec4(world, 1.0);
}
