// The sea surface from below: bright where the sky shows through (Snell's window), with moving ripples.
in vec3 v_world;
out vec4 frag_colour;
void main() {
  vec3 to_frag = v_world - u_camera_pos;
  vec3 dir = normalize(to_frag);
  float ripple = 0.5 + 0.25 * sin(v_world.x * 0.9 + u_time * 1.3) * sin(v_world.y * 0.7 - u_time * 1.1) +
                 0.25 * sin((v_world.x - v_world.y) * 2.3 + u_time * 2.1);
  float window = smoothstep(0.62, 0.85, -dir.z);  // steep views see the sky
  vec3 sky = vec3(0.72, 0.90, 0.97);
  vec3 mirror = water_colour(vec3(dir.xy, -dir.z), 0.0) * 1.15;  // total internal reflection outside it
  vec3 c = mix(mirror, sky, window) * (0.85 + 0.3 * ripple);
  frag_colour = vec4(apply_fog(c, v_world), 1.0);
}
