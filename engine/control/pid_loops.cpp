#include "control/pid_loops.hpp"

namespace divesim::control {

using model::Polynomial;
using model::TransferFunction;

TransferFunction pitch_pid_compensator(const PitchPidGains& g, double lag) {
  TransferFunction k;
  k.num = Polynomial(3);
  k.num << g.scale * g.K_d, g.scale * g.K_p, g.scale * g.K_i;
  k.num = model::poly_trim(k.num, 0.0);
  k.den = Polynomial(2);
  k.den << 1.0, 0.0;
  if (lag > 0.0) {
    Polynomial a(2);
    a << lag, 1.0;
    k.den = model::poly_multiply(k.den, a);
  }
  return k;
}

TransferFunction pitch_pid_open_loop(const TransferFunction& pitch, const PitchPidGains& g, double lag) {
  return model::series(pitch * -1.0, pitch_pid_compensator(g, lag));
}

TransferFunction depth_pi_open_loop(const TransferFunction& pitch, const TransferFunction& depth,
                                    const PitchPidGains& g, const DepthPiGains& outer, double lag) {
  const TransferFunction k = pitch_pid_compensator(g, lag);
  TransferFunction c;
  c.num = Polynomial(2);
  c.num << outer.K_pz, outer.K_iz;
  c.den = Polynomial(2);
  c.den << 1.0, 0.0;
  // 1 - K G_theta = (D_k D_theta - N_k N_theta) / (D_k D_theta).
  const Polynomial dk_dt = model::poly_multiply(k.den, pitch.den);
  const Polynomial closed = model::poly_add(dk_dt, -model::poly_multiply(k.num, pitch.num));
  TransferFunction l;
  l.num =
      model::poly_multiply(model::poly_multiply(depth.num, k.num), model::poly_multiply(c.num, pitch.den));
  l.den = model::poly_multiply(model::poly_multiply(depth.den, c.den), closed);
  const double lead = l.den(0);
  l.num /= lead;
  l.den /= lead;
  return l.cancelled(1e-4);
}

}  // namespace divesim::control
