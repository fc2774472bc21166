in vec4 v_colour;
in vec3 v_world;
out vec4 frag_colour;
void main() {
  frag_colour = vec4(apply_fog(v_colour.rgb, v_world), v_colour.a);
}
