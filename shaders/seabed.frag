in vec3 v_world;
uniform sampler2D u_texture;
uniform float u_tile_m;  // texture repeat [m]
out vec4 frag_colour;
// Moving caustics: two drifting interference patterns, strongest in shallow water.
float caustics(vec2 p) {
  float a = sin(p.x * 1.7 + u_time * 0.9) * sin(p.y * 1.3 - u_time * 0.7);
  float b = sin((p.x + p.y) * 1.1 - u_time * 1.1) * sin((p.x - p.y) * 0.9 + u_time * 0.5);
  return pow(clamp(0.5 + 0.5 * (a + b) * 0.5, 0.0, 1.0), 6.0);
}
void main() {
  vec3 albedo = texture(u_texture, v_world.xy / u_tile_m).rgb;
  vec3 c = shade(albedo, vec3(0.0, 0.0, -1.0), v_world, 8.0, 0.0);
  c += albedo * sunlight_at(v_world.z) * 0.9 * caustics(v_world.xy) * exp(-v_world.z / 25.0);
  frag_colour = vec4(apply_fog(c, v_world), 1.0);
}
