in vec3 v_world;
in vec3 v_normal;
in vec3 v_color;
out vec4 frag_colour;
// A paint for the hull's own colour (u_paint_from), applied when u_paint.a is 1: the vehicles of a
// comparison (render/fleet.hpp). 0 (the default): the mesh's colours.
uniform vec4 u_paint;
uniform vec3 u_paint_from;
void main() {
  // Only faces turned toward the camera are drawn (back faces culled); at the silhouette a smooth normal
  // may turn slightly away, which shade() renders as the dark rim it is.
  vec3 albedo = v_color;
  if (u_paint.a > 0.5 && distance(v_color, u_paint_from) < 0.01) albedo = u_paint.rgb;
  vec3 c = shade(albedo, v_normal, v_world, 48.0, 0.35);
  frag_colour = vec4(apply_fog(c, v_world), 1.0);
}
