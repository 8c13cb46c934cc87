"""Python twin of the C++ posture computed-torque baseline
(controllers/baseline/baseline_controllers.cc, PostureComputedTorque):

    a         = kp (theta_d - theta) - kd dtheta
    tau_gen   = D(theta) a + C(theta, dtheta) dtheta + G(theta)    (seed 000 (2a) without lambda)
    tau_joint = S^-1 tau_gen                      (actuated ankle)
    tau_joint = (0, pinv(S[:, 1:]) tau_gen)       (ankle passive: least squares on the 4 internal joints)

with D, C, G of the believed model (fivelink.Robot.inverse_dynamics) and
S = fivelink.joint_torque_map(). theta_d defaults to the posture at reset(),
as the C++ builder's default (controller.options.theta_desired = the initial
theta). The module's bench (fivelink.bench) times it; examples/python/posture_ct.py
runs it.

Written for speed the way a Python user would: on 5-vectors, plain float
arithmetic costs less than numpy calls (each of which costs more than its
maths), the model call writes into an array allocated once (out=), and the
joint-torque map is applied in closed form. S maps joint torques to
generalised forces on the absolute angles (tau_gen = S tau_joint); its
columns of the internal joints all sum to zero and span every zero-sum
vector, so:

- S^-1: u0 = -(g1 + ... + g5), u1 = -(g2 + ... + g5), u2 = -(g3 + g4 + g5),
  u3 = g4 + g5, u4 = g5;
- least squares on the internal joints: the residual is the mean
  m = (g1 + ... + g5) / 5 on every angle (the moment about the stance foot
  only the ankle could supply), and the rest is met exactly:
  u1 = g1 - m, u2 = g1 + g2 - 2 m, u3 = g4 + g5 - 2 m, u4 = g5 - m.

tests/python/test_twin.py checks both maps against the matrices and the
torques against the C++ controller's on the same states.
"""
import numpy as np

from ._core import Robot


class PostureCT:
    def __init__(self, robot_name, stance=0, kp=400.0, kd=40.0, theta_desired=None, ankle_torque=False):
        self.robot = Robot(robot_name, stance)
        self._stance = stance
        self.kp, self.kd = float(kp), float(kd)
        if theta_desired is not None and len(theta_desired) != 5:
            raise ValueError(f"theta_desired must be 5 absolute link angles (rad), got {theta_desired!r}")
        self.theta_d = None if theta_desired is None else tuple(float(x) for x in theta_desired)
        self.ankle = bool(ankle_torque)
        self.error = (0.0,) * 5
        self._tau_gen = np.zeros(5)  # inverse_dynamics writes tau_gen here every step

    def name(self):
        return "posture_ct_py"

    def stance(self):
        return self._stance

    def reset(self, obs):
        if self.theta_d is None:
            self.theta_d = tuple(obs.theta.tolist())

    def compute(self, obs, dt):
        th, dth = obs.theta, obs.dtheta
        t1, t2, t3, t4, t5 = th.tolist()
        w1, w2, w3, w4, w5 = dth.tolist()
        r1, r2, r3, r4, r5 = self.theta_d
        kp, kd = self.kp, self.kd
        e1, e2, e3, e4, e5 = self.error = (r1 - t1, r2 - t2, r3 - t3, r4 - t4, r5 - t5)
        a = (kp * e1 - kd * w1, kp * e2 - kd * w2, kp * e3 - kd * w3, kp * e4 - kd * w4, kp * e5 - kd * w5)
        g1, g2, g3, g4, g5 = self.robot.inverse_dynamics(th, dth, a, self._tau_gen).tolist()
        if self.ankle:
            return [-(g1 + g2 + g3 + g4 + g5), -(g2 + g3 + g4 + g5), -(g3 + g4 + g5), g4 + g5, g5]
        m = (g1 + g2 + g3 + g4 + g5) / 5.0
        return [0.0, g1 - m, g1 + g2 - 2.0 * m, g4 + g5 - 2.0 * m, g5 - m]

    def signals(self):
        return [{"name": f"err_theta{i}", "unit": "rad", "quantity": "tracking_error",
                 "meaning": f"theta_d - theta of link {i}", "index": i} for i in range(1, 6)]

    def signal_values(self):
        return self.error
