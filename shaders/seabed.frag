in vec2 v_uv;  // texture coordinates: world x, y over the repeat
flat in vec3 v_light;
flat in vec3 v_caustic;
in vec4 v_fog;
in float v_lod;
uniform sampler2D u_texture;
out vec4 frag_colour;
// Moving caustics: two drifting interference patterns, sharpened (cubed) into bright filaments.
in vec3 v_phase;  // in turns
float caustics() {
  vec3 w = wave(v_phase);
  float a = w.x * w.y;
  float b = w.z;
  float c = clamp(0.5 + 0.25 * (a + b), 0.0, 1.0);
  return c * c * c;
}
void main() {
  vec3 albedo = textureLod(u_texture, v_uv, v_lod).rgb;
  vec3 c = albedo * (v_light + v_caustic * caustics());
  frag_colour = vec4(mix(c, v_fog.rgb, v_fog.a), 1.0);
}
