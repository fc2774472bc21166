in vec3 v_world;
flat in vec3 v_light;
flat in vec3 v_caustic;
in vec4 v_fog;
in float v_lod;
uniform sampler2D u_texture;
uniform float u_tile_m;  // texture repeat [m]
out vec4 frag_colour;
// Moving caustics: two drifting interference patterns, sharpened (cubed) into bright filaments.
float caustics(vec2 p) {
  float a = sin(p.x * 1.7 + u_time * 0.9) * sin(p.y * 1.3 - u_time * 0.7);
  float b = sin((p.x + p.y) * 1.1 - u_time * 1.1);
  float c = clamp(0.5 + 0.25 * (a + b), 0.0, 1.0);
  return c * c * c;
}
void main() {
  vec3 albedo = textureLod(u_texture, v_world.xy / u_tile_m, v_lod).rgb;
  vec3 c = albedo * (v_light + v_caustic * caustics(v_world.xy));
  frag_colour = vec4(mix(c, v_fog.rgb, v_fog.a), 1.0);
}
