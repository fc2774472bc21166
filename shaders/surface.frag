// The calm sea surface from below (a level quad).
in vec3 v_world;
out vec4 frag_colour;
void main() {
  vec3 dir = normalize(v_world - u_camera_pos);
  frag_colour = vec4(apply_fog(surface_colour(v_world, dir, vec3(0.0, 0.0, 1.0)), v_world), 1.0);
}
