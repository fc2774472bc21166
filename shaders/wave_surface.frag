// The sea surface with waves, from below: as the calm one, with the local normal.
in vec3 v_world;
in vec3 v_normal;
out vec4 frag_colour;
void main() {
  vec3 dir = normalize(v_world - u_camera_pos);
  frag_colour = vec4(apply_fog(surface_colour(v_world, dir, normalize(v_normal)), v_world), 1.0);
}
