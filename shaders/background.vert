// One triangle covering the screen, on the far plane so it is drawn last and only where nothing else
// is. The view ray is computed per vertex: before normalising, (M^-1 p).xyz - eye * (M^-1 p).w is linear
// in screen position, so interpolating it is exact.
uniform mat4 u_inverse_view_projection;
out vec3 v_ray;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vec4 far_point = u_inverse_view_projection * vec4(p, 1.0, 1.0);
  v_ray = far_point.xyz - u_camera_pos * far_point.w;
  gl_Position = vec4(p, 1.0, 1.0);
}
