// Lines of constant pixel width (trail, reference line, depth ruler): each segment is a screen-aligned
// quad. The segment is clipped against the near plane first so lines passing the camera do not explode.
layout(location = 0) in vec3 a_start;
layout(location = 1) in vec3 a_end;
layout(location = 2) in vec2 a_corner;  // x: 0 start / 1 end; y: -1 / +1 side
layout(location = 3) in vec4 a_colour;
layout(location = 4) in float a_width;  // [px]
uniform mat4 u_view_projection;
uniform vec2 u_viewport;                // [px]
out vec4 v_colour;
out vec3 v_world;
void main() {
  vec4 a = u_view_projection * vec4(a_start, 1.0);
  vec4 b = u_view_projection * vec4(a_end, 1.0);
  vec3 wa = a_start;
  vec3 wb = a_end;
  const float near_w = 0.05;
  if (a.w < near_w && b.w < near_w) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); v_colour = vec4(0.0); v_world = wa; return; }
  if (a.w < near_w) { float s = (near_w - a.w) / (b.w - a.w); a = mix(a, b, s); wa = mix(wa, wb, s); }
  if (b.w < near_w) { float s = (near_w - b.w) / (a.w - b.w); b = mix(b, a, s); wb = mix(wb, wa, s); }
  vec2 sa = a.xy / a.w * u_viewport;
  vec2 sb = b.xy / b.w * u_viewport;
  vec2 dir = sb - sa;
  dir = length(dir) > 1e-6 ? normalize(dir) : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  vec4 p = a_corner.x < 0.5 ? a : b;
  p.xy += normal * a_corner.y * a_width / u_viewport * p.w;
  gl_Position = p;
  v_colour = a_colour;
  v_world = a_corner.x < 0.5 ? wa : wb;
}
