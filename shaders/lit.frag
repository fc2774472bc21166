in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
out vec4 frag_colour;
void main() {
  // Meshes are drawn without face culling (thin fins); turn normals toward the viewer.
  vec3 n = normalize(v_normal);
  if (dot(n, u_camera_pos - v_world) < 0.0) n = -n;
  vec3 c = shade(v_color, n, v_world, 48.0, 0.35);
  frag_colour = vec4(apply_fog(c, v_world), 1.0);
}
