// The depth reference as a translucent tint, strongest near the vehicle and fading with distance, so it
// marks the depth without reading as a second seabed (the reference line gives the exact level).
in vec3 v_world;
uniform vec4 u_colour;
out vec4 frag_colour;
void main() {
  float dist = length(v_world - u_camera_pos);
  float alpha = u_colour.a * exp(-0.035 * dist);
  frag_colour = vec4(apply_fog(u_colour.rgb, v_world), alpha);
}
