// Shared underwater optics (concatenated into other shaders after #version). World frame is NED: z down,
// depth = z. Light from the sun is attenuated with depth per colour channel (Beer-Lambert; red goes first,
// as in clear coastal water), and everything fades into the water colour with distance (fog per fragment:
// interpolating a per-vertex distance is wrong across large quads, platform.md pitfall 7).
uniform vec3 u_camera_pos;   // NED [m]
uniform float u_time;        // animation time [s]

const vec3 kAttenuation = vec3(0.050, 0.026, 0.020);  // [1/m] per channel (softened for legibility)
const vec3 kSunColour = vec3(1.0, 0.97, 0.90);
const vec3 kSunDir = normalize(vec3(0.35, 0.25, 1.0)); // direction the light travels (down, NED)
const float kFogDensity = 0.016;                       // [1/m]: about 60 m visibility

// sin(2 pi t) for t in turns, to within 0.056: a parabola per half turn, a few operations where llvmpipe's
// sin() costs dozens (the seabed's caustics and the calm surface's ripples).
vec3 wave(vec3 t) {
  vec3 s = fract(t) * 2.0 - 1.0;
  return -4.0 * s * (1.0 - abs(s));
}

vec3 sunlight_at(float depth) {
  return kSunColour * exp(-kAttenuation * max(depth, 0.0));
}

// Colour of open water seen along a direction from a given depth: bright toward the surface, dark below.
vec3 water_colour(vec3 dir, float depth) {
  vec3 shallow = vec3(0.16, 0.50, 0.62);
  vec3 deep = vec3(0.010, 0.060, 0.120);
  float d = max(depth, 0.0);
  vec3 base = mix(deep, shallow, exp(-d / 38.0));
  float up = -dir.z;  // 1 looking straight up
  float glow = smoothstep(-0.6, 1.0, up);
  return base * (0.45 + 0.75 * glow);
}

// The water between the camera and a point: its colour (rgb) and how much of the point it hides (a).
vec4 fog_at(vec3 world_pos) {
  vec3 to_frag = world_pos - u_camera_pos;
  float dist = length(to_frag);
  float mid_depth = 0.5 * (world_pos.z + u_camera_pos.z);
  return vec4(water_colour(to_frag / max(dist, 1e-4), mid_depth), 1.0 - exp(-kFogDensity * dist));
}

vec3 apply_fog(vec3 colour, vec3 world_pos) {
  vec4 fog = fog_at(world_pos);
  return mix(colour, fog.rgb, fog.a);
}

// Lambert + Blinn-Phong under the attenuated sun, plus ambient in-scattered light of the water's colour.
vec3 shade(vec3 albedo, vec3 normal, vec3 world_pos, float shininess, float specular) {
  vec3 n = normalize(normal);
  vec3 to_light = -kSunDir;
  vec3 light = sunlight_at(world_pos.z);
  vec3 view = normalize(u_camera_pos - world_pos);
  float diffuse = max(dot(n, to_light), 0.0);
  // Light bounced from below (seabed, water) so undersides are not black.
  float bounce = 0.25 * max(dot(n, vec3(0.0, 0.0, 1.0)), 0.0);
  vec3 h = normalize(to_light + view);
  float spec = specular * pow(max(dot(n, h), 0.0), shininess) * step(0.0, dot(n, to_light));
  // Mostly neutral ambient with a little of the water's colour: enough to read as underwater while the
  // hull keeps its own colour.
  vec3 ambient = mix(vec3(0.36), water_colour(n, world_pos.z) * 1.6, 0.3);
  return albedo * (ambient + light * (0.95 * diffuse + bounce)) + light * spec;
}
