"""The built-in cascade PID depth autopilot ("pid", engine/control/pid_depth.cpp), written in Python.

A line-for-line port, with the same parameters (names, ranges, defaults) and signals, so that
divesim.run(scenario, controller=CascadePid()) gives the telemetry of the C++ controller (the
test suite checks it to 1e-12). Start from it to write a controller of your own.

    /usr/bin/python3 examples/python/compare_controllers.py      # with the built-in ones
"""

import math

import divesim

MIN_CONTROL_SPEED = 0.1  # [m/s], control/speed_schedule.hpp
RAD_PER_DEG = math.pi / 180.0
PITCH_LIMITS = ((0.5, 8.0), (1.0, 15.0), (1.5, 20.0), (2.0, 25.0))  # speed [m/s], limit [deg]


def pitch_limit_for_speed(u):
    """The fin-limited pitch command at surge speed u [rad] (model.md 2.5)."""
    if u <= PITCH_LIMITS[0][0]:
        return PITCH_LIMITS[0][1] * RAD_PER_DEG
    for (u0, l0), (u1, l1) in zip(PITCH_LIMITS, PITCH_LIMITS[1:]):
        if u <= u1:
            s = (u - u0) / (u1 - u0)
            return (l0 + s * (l1 - l0)) * RAD_PER_DEG
    return PITCH_LIMITS[-1][1] * RAD_PER_DEG


def clamp(v, lo, hi):
    return lo if v < lo else hi if hi < v else v


class CriticallyDampedFilter:
    """omega^2 / (s + omega)^2, exact for an input held over the step."""

    def __init__(self, omega=1.0):
        self.omega, self.y, self.y_dot = omega, 0.0, 0.0

    def reset(self, y=0.0):
        self.y, self.y_dot = y, 0.0

    def step(self, target, dt):
        w = self.omega
        decay = math.exp(-w * dt)
        e, e_dot = self.y - target, self.y_dot
        self.y = target + decay * ((1.0 + w * dt) * e + dt * e_dot)
        self.y_dot = decay * (-w * w * dt * e + (1.0 - w * dt) * e_dot)


class CascadePid(divesim.Controller):
    """Prefilter, PI depth loop with a speed-scheduled pitch limit, PID pitch loop with feed-forward."""

    name = "python_pid"
    role = "depth"
    parameters = [
        divesim.Param("prefilter_omega", "rad/s", "depth-reference prefilter bandwidth; 0 uses the reference", 0.0, 10.0),
        divesim.Param("K_pz", "rad/m", "depth proportional gain at <= 0.5 m/s", 0.0, 10.0),
        divesim.Param("K_pz_fast", "rad/m", "depth proportional gain at >= 1 m/s", 0.0, 10.0),
        divesim.Param("K_iz", "rad/(m s)", "depth integral gain", 0.0, 1.0),
        divesim.Param("schedule_theta_max", "-", "1: pitch limit from the speed schedule", 0.0, 1.0, "flag"),
        divesim.Param("theta_max_deg", "deg", "pitch limit when schedule_theta_max = 0", 0.1, 90.0),
        divesim.Param("K_p", "-", "pitch proportional gain (at u_ref)", 0.0, 100.0),
        divesim.Param("K_d", "s", "pitch-rate gain (at u_ref)", 0.0, 200.0),
        divesim.Param("K_i", "1/s", "pitch integral gain (at u_ref)", 0.0, 50.0),
        divesim.Param("schedule_gains", "-", "1: scale K_p, K_d, K_i by (u_ref/u)^2", 0.0, 1.0, "flag"),
        divesim.Param("u_ref", "m/s", "speed at which K_p, K_d, K_i apply", 0.05, 10.0),
        divesim.Param("BG_B", "N m/rad", "model: hydrostatic pitch stiffness", 0.0, 1e5),
        divesim.Param("M_ds", "kg", "model: fin moment per u^2 delta_s (negative)", -1e5, -1.0),
    ]
    signals = [
        divesim.Signal("z_f", "m", "prefiltered depth reference"),
        divesim.Signal("e_z", "m", "depth error z_f - z"),
        divesim.Signal("I_z", "m s", "depth-error integral"),
        divesim.Signal("theta_d", "rad", "pitch command of the outer loop"),
        divesim.Signal("outer_saturated", "-", "1 while theta_d is at its limit"),
        divesim.Signal("e_theta", "rad", "pitch error theta - theta_d"),
        divesim.Signal("I_theta", "rad s", "pitch-error integral"),
        divesim.Signal("feedforward", "rad", "hydrostatic feed-forward"),
        divesim.Signal("gain_scale", "-", "inner-loop gain schedule (u_ref/u)^2"),
        divesim.Signal("delta_s", "rad", "stern-plane command"),
    ]

    def __init__(self, **gains):
        self.prefilter_omega, self.K_pz, self.K_pz_fast, self.K_iz = 0.05, 0.06, 0.1, 5e-4
        self.schedule_theta_max, self.theta_max_deg = 1.0, 8.0
        self.K_p, self.K_d, self.K_i, self.schedule_gains, self.u_ref = 3.0, 4.0, 0.3, 1.0, 0.5
        self.BG_B, self.M_ds = 897.8, -791.3
        for name, value in gains.items():
            setattr(self, name, value)
        self.prefilter = CriticallyDampedFilter()
        self.reset()

    def reset(self):
        self.initialised = False
        self.I_z = self.I_theta = 0.0
        self.z_f = self.e_z = self.theta_d = self.outer_saturated = self.delta_s = 0.0
        self.e_theta = self.feedforward = 0.0
        self.gain_scale = 1.0

    def update(self, m, ref, fb, dt):
        if not self.initialised:
            self.prefilter.reset(m.z)
            self.initialised = True
        self.prefilter.omega = self.prefilter_omega if self.prefilter_omega > 0.0 else 1.0
        u = max(m.u, MIN_CONTROL_SPEED)
        if self.prefilter_omega > 0.0:
            self.z_f = self.prefilter.y
            self.prefilter.step(ref.z, dt)
        else:
            self.z_f = ref.z
        self.e_z = self.z_f - m.z
        blend = clamp((u - 0.5) / 0.5, 0.0, 1.0)
        k_pz = self.K_pz + blend * (self.K_pz_fast - self.K_pz)
        if self.schedule_theta_max != 0.0:
            theta_max = pitch_limit_for_speed(u)
        else:
            theta_max = self.theta_max_deg * math.pi / 180.0
        demand = k_pz * self.e_z + self.K_iz * self.I_z
        high, low = demand >= theta_max, demand <= -theta_max
        self.outer_saturated = 1.0 if high or low else 0.0
        self.theta_d = -clamp(demand, -theta_max, theta_max)
        winds_up = (high and self.e_z > 0.0) or (low and self.e_z < 0.0)
        if not winds_up and not fb.stern_saturated:
            self.I_z += self.e_z * dt
        # The pitch loop (control/pitch_pid_law.cpp).
        self.gain_scale = (self.u_ref / u) * (self.u_ref / u) if self.schedule_gains != 0.0 else 1.0
        self.e_theta = m.theta - self.theta_d
        if not fb.stern_saturated:
            self.I_theta += self.e_theta * dt
        self.feedforward = self.BG_B * math.sin(self.theta_d) / (self.M_ds * u * u)
        self.delta_s = self.gain_scale * (self.K_p * self.e_theta + self.K_d * m.q + self.K_i * self.I_theta) \
            + self.feedforward
        return self.delta_s, self.theta_d

    def signal_values(self):
        return (self.z_f, self.e_z, self.I_z, self.theta_d, self.outer_saturated, self.e_theta, self.I_theta,
                self.feedforward, self.gain_scale, self.delta_s)
