// Open water behind everything, the same colour the fog fades to, so distant geometry dissolves into it.
in vec3 v_ray;
out vec4 frag_colour;
void main() {
  vec3 dir = normalize(v_ray);
  frag_colour = vec4(water_colour(dir, u_camera_pos.z + 20.0 * dir.z), 1.0);
}
