// The far seabed, beyond the slant distance where the fog has hidden the sand's detail: its mean colour
// under the caustics' mean light, the same colour the near part (seabed.frag) has faded to there.
void main() { frag_colour = seabed_colour(u_mean_albedo, kCausticsMean); }
