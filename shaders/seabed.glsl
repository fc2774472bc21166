// What the seabed's two shaders share (seabed_rings.hpp): the near part's, with the sand's texture and
// the moving caustics, and the far part's, where the fog has hidden them and their means stand in.
flat in vec3 v_light;    // sunlight times the Lambert term plus ambient, on a level floor
flat in vec3 v_caustic;  // strength of the caustics
in vec4 v_fog;           // fog colour and amount (fog_at)
uniform vec3 u_mean_albedo;  // the texture's mean colour (Texture::mean_rgb)
// The mean of caustics() over its phases (uniform and independent over a far stretch of floor).
const float kCausticsMean = 0.2017;
out vec4 frag_colour;

vec4 seabed_colour(vec3 albedo, float caustics) {
  vec3 c = albedo * (v_light + v_caustic * caustics);
  return vec4(mix(c, v_fog.rgb, v_fog.a), 1.0);
}
