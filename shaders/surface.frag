// The calm sea surface from below (a level quad, surface.vert).
in vec3 v_world;
in vec3 v_ripple_phase;  // in turns
out vec4 frag_colour;
void main() {
  vec3 dir = normalize(v_world - u_camera_pos);
  vec3 c = surface_colour(dir, vec3(0.0, 0.0, 1.0), ripple_of(wave(v_ripple_phase)));
  frag_colour = vec4(apply_fog(c, v_world), 1.0);
}
