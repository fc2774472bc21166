// Open water behind everything, the same colour the fog fades to, so distant geometry dissolves into it.
in vec2 v_ndc;
uniform mat4 u_inverse_view_projection;
out vec4 frag_colour;
void main() {
  vec4 far_point = u_inverse_view_projection * vec4(v_ndc, 1.0, 1.0);
  vec3 dir = normalize(far_point.xyz / far_point.w - u_camera_pos);
  frag_colour = vec4(water_colour(dir, u_camera_pos.z + 20.0 * dir.z), 1.0);
}
