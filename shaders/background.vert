// Open water behind everything (open_water_band.hpp): a band of a cylinder around the camera, between the
// seabed's edge and the surface's reach, or, when the camera is not between the two, one triangle over the
// whole screen on the far plane. Either way it is drawn last and shows only where nothing else is. The
// view ray is computed per vertex: on the cylinder's flat faces the world point is affine, and before
// normalising (M^-1 p).xyz - eye * (M^-1 p).w is linear in screen position, so interpolating is exact.
uniform mat4 u_inverse_view_projection;
uniform mat4 u_view_projection;
uniform int u_band_segments;  // faces around the cylinder; 0: the whole screen
uniform vec3 u_band;          // the cylinder's radius [m], its top and bottom z [m, NED]
out vec3 v_ray;
void main() {
  if (u_band_segments == 0) {
    vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
    vec4 far_point = u_inverse_view_projection * vec4(p, 1.0, 1.0);
    v_ray = far_point.xyz - u_camera_pos * far_point.w;
    gl_Position = vec4(p, 1.0, 1.0);
    return;
  }
  // A triangle strip: vertex 2k on the top edge, 2k + 1 on the bottom one, at angle k of the segments.
  float angle = 6.2831853 * float((gl_VertexID / 2) % u_band_segments) / float(u_band_segments);  // closes exactly
  vec3 world = vec3(u_camera_pos.xy + u_band.x * vec2(cos(angle), sin(angle)),
                    (gl_VertexID & 1) == 0 ? u_band.y : u_band.z);
  v_ray = world - u_camera_pos;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
