in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
out vec4 frag_colour;
void main() {
  // Only faces turned toward the camera are drawn (back faces culled); at the silhouette a smooth normal
  // may turn slightly away, which shade() renders as the dark rim it is.
  vec3 c = shade(v_color, v_normal, v_world, 48.0, 0.35);
  frag_colour = vec4(apply_fog(c, v_world), 1.0);
}
