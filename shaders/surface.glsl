// The ripples' three phases at a point, in turns: affine in x and y, so a level grid's vertices can carry
// them (the calm surface), and ripple_of() their sines (or wave(): the same to within 0.056).
vec3 ripple_phases(vec3 world) {
  return vec3(world.x * 0.9 + u_time * 1.3, world.y * 0.7 - u_time * 1.1, (world.x - world.y) * 2.3 + u_time * 2.1) /
         6.2831853;
}
float ripple_of(vec3 s) { return 0.5 + 0.25 * s.x * s.y + 0.25 * s.z; }

// The sea surface seen from below along dir (camera to fragment), with the local normal n pointing down
// into the water ((0, 0, 1) for a calm sea): bright where the sky shows through (Snell's window, which
// tilts with the wave slope), the water mirrored by total internal reflection outside it, and ripples.
// Wave faces turned toward the sun pass more light than the calm surface, faces turned away less
// (relative to the calm surface, so a calm sea looks the same with or without this term).
// ripple: the ripples' brightness, ripple_of() the sines of ripple_phases().
vec3 surface_colour(vec3 dir, vec3 n, float ripple) {
  float window = smoothstep(0.62, 0.85, dot(dir, -n));  // steep views see the sky
  vec3 sky = vec3(0.72, 0.90, 0.97);
  vec3 mirror = water_colour(reflect(dir, n), 0.0) * 1.15;
  float facing = pow(max(dot(n, kSunDir), 0.0), 6.0) / pow(kSunDir.z, 6.0);
  return mix(mirror, sky, window) * (0.85 + 0.3 * ripple) * clamp(facing, 0.5, 1.5);
}
