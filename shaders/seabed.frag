// The near seabed: the sand's texture under moving caustics, both fading to their means as the fog
// thickens (v_detail_fade), so that the far part (seabed_far.frag) continues it without a seam.
in vec2 v_uv;  // texture coordinates: world x, y over the repeat
in float v_lod;
in float v_detail_fade;
uniform sampler2D u_texture;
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
  vec3 albedo = mix(textureLod(u_texture, v_uv, v_lod).rgb, u_mean_albedo, v_detail_fade);
  frag_colour = seabed_colour(albedo, mix(caustics(), kCausticsMean, v_detail_fade));
}
