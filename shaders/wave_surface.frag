// The sea surface with waves, from below: as the calm one, with the local normal.
in vec3 v_world;
in vec3 v_normal;
out vec4 frag_colour;
void main() {
  vec3 dir = normalize(v_world - u_camera_pos);
  float ripple = ripple_of(sin(6.2831853 * ripple_phases(v_world)));
  frag_colour = vec4(apply_fog(surface_colour(dir, normalize(v_normal), ripple), v_world), 1.0);
}
