"""Python twin of the C++ posture computed-torque baseline
(controllers/baseline_controllers.cc, PostureComputedTorque):

    tau_gen   = D(theta) [kp (theta_d - theta) - kd dtheta] + C(theta, dtheta) dtheta + G(theta)
    tau_joint = S^-1 tau_gen                     (actuated ankle)
    tau_joint = (0, pinv(S[:, 1:]) tau_gen)      (ankle passive: least squares on the 4 internal joints)

with D, C, G of the believed model (fivelink.Robot) and S = fivelink.joint_torque_map().
theta_d defaults to the posture at reset(), as the C++ builder's default
(controller.options.theta_desired = the initial theta).

Run it: PYTHONPATH=build/python /usr/bin/python3 examples/python/posture_ct.py [SCENARIO.toml]
"""
import sys

import numpy as np

import fivelink


class PostureCT:
    def __init__(self, robot_name, stance=0, kp=400.0, kd=40.0, theta_desired=None, ankle_torque=False):
        self.robot = fivelink.Robot(robot_name, stance)
        self._stance = stance
        # gains as 5-vectors: array-array products are the cheap numpy path (same numbers)
        self.kp, self.kd = np.full(5, float(kp)), np.full(5, float(kd))
        self.theta_d = None if theta_desired is None else np.array(theta_desired, dtype=float)
        self.ankle = ankle_torque
        S = fivelink.joint_torque_map()
        self.S_inv = np.linalg.inv(S)
        # row 0 (the passive ankle) is zero: tau_joint = P tau_gen in one product
        self.internal_pinv = np.vstack([np.zeros((1, 5)), np.linalg.pinv(S[:, 1:])])
        self.error = np.zeros(5)

    def name(self):
        return "posture_ct_py"

    def stance(self):
        return self._stance

    def reset(self, obs):
        if self.theta_d is None:
            self.theta_d = np.array(obs.theta)

    def compute(self, obs, dt):
        th, dth = obs.theta, obs.dtheta
        self.error = self.theta_d - th
        a = self.kp * self.error - self.kd * dth
        tau_gen = self.robot.inverse_dynamics(th, dth, a)
        return (self.S_inv if self.ankle else self.internal_pinv).dot(tau_gen)

    def signals(self):
        return [{"name": f"err_theta{i}", "unit": "rad", "quantity": "tracking_error",
                 "meaning": f"theta_d - theta of link {i}", "index": i} for i in range(1, 6)]

    def signal_values(self):
        return self.error


def main(argv):
    scenario = argv[1] if len(argv) > 1 else "bench/scenarios/dehghani_stand.toml"
    import tomllib
    with open(scenario, "rb") as f:
        table = tomllib.load(f)
    params = (table.get("controller", {}).get("believed_robot") or table.get("controller", {}).get("believed_params")
              or table.get("plant", {}).get("robot") or table.get("plant", {}).get("params", "dehghani"))
    options = table.get("controller", {}).get("options", {})
    stance = table.get("initial", {}).get("stance", "left")
    ctl = PostureCT(params, 0 if stance == "left" else 1, options.get("kp", 400.0), options.get("kd", 40.0),
                    options.get("theta_desired"), options.get("ankle_torque", False))
    r = fivelink.run(scenario, controller=ctl)
    print(f"{r.summary['scenario']}: {r.status}, {r.summary['duration_s']:.3f} s, "
          f"max |err| = {np.abs(np.stack([r.trace[f'err_theta{i}'] for i in range(1, 6)])).max():.3e} rad")


if __name__ == "__main__":
    main(sys.argv)
