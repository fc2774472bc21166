// The depth reference as a translucent tint, strongest near the vehicle and fading with distance, so it
// marks the depth without reading as a second seabed (the reference line gives the exact level). The
// fade with distance stands in for fog: a translucent tint needs no more, and it covers many pixels.
in float v_fade;
uniform vec4 u_colour;
out vec4 frag_colour;
void main() {
  frag_colour = vec4(u_colour.rgb, u_colour.a * v_fade);
}
