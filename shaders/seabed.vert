// The seabed, rings around the camera (engine/render/seabed_rings.hpp). Its depth is the same everywhere, so the
// sunlight reaching it and the light it scatters back are computed once per vertex here instead of once
// per pixel; so is the fog, which varies smoothly over the grid's cells (a few metres where the camera
// looks, the fog's distance scale is 60 m), unlike across one 800 m quad (platform.md pitfall 7). The
// near and far parts' programs share this shader; invariant, so that their shared ring has the same
// positions in both and no pixel along it is left out or drawn twice.
invariant gl_Position;
layout(location = 0) in vec2 a_corner;  // offset from u_centre in units of u_half_size
uniform vec3 u_centre;                  // NED [m]
uniform float u_half_size;              // [m]
uniform mat4 u_view_projection;
uniform float u_texels_per_m;  // the texture's width over its repeat
uniform float u_focal_px;      // frame height / (2 tan(fov_y / 2))
uniform float u_tile_m;  // texture repeat [m]
out vec2 v_uv;         // texture coordinates (affine in the world's x, y: exact when interpolated)
// Both depend on the depth only, so they are the same at every vertex of the level floor: flat, which
// spares the rasterizer interpolating them per pixel.
flat out vec3 v_light;    // sunlight times the Lambert term plus ambient, on a level floor
flat out vec3 v_caustic;  // strength of the moving caustics (shallow water only)
out vec4 v_fog;       // fog colour and amount (fog_at)
// The texture's mip level, as the sampler would pick it from the pixel's footprint (texels along its
// longer side: distance over focal length, stretched by 1 / cos of the angle to the floor's normal). It
// changes slowly over the grid, and giving it spares the sampler the per-pixel derivatives.
out float v_lod;
out vec3 v_phase;
uniform vec2 u_detail_fade_m;  // slant distances [m] over which the detail fades (SeabedDetail)
out float v_detail_fade;       // 0: the texture and caustics in full; 1: their means
void main() {
  vec3 world = u_centre + vec3(a_corner * u_half_size, 0.0);
  v_uv = world.xy / u_tile_m;
  vec3 sun = sunlight_at(world.z);
  vec3 up = vec3(0.0, 0.0, -1.0);
  vec3 ambient = mix(vec3(0.36), water_colour(up, world.z) * 1.6, 0.3);
  v_light = ambient + sun * 0.95 * max(dot(up, -kSunDir), 0.0);
  v_caustic = sun * 0.9 * exp(-world.z / 25.0);
  v_fog = fog_at(world);
  vec3 to_vertex = world - u_camera_pos;
  float distance = length(to_vertex);
  float cos_incidence = max(abs(to_vertex.z) / max(distance, 1e-4), 0.02);
  v_lod = log2(max(u_texels_per_m * distance / (u_focal_px * cos_incidence), 1e-6));
  v_detail_fade = smoothstep(u_detail_fade_m.x, u_detail_fade_m.y, distance);
  v_phase = vec3(world.x * 1.7 + u_time * 0.9, world.y * 1.3 - u_time * 0.7, (world.x + world.y) * 1.1 - u_time * 1.1) / 6.2831853;
  gl_Position = u_view_projection * vec4(world, 1.0);
}
