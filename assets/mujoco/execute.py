#!/usr/bin/env python3
"""A limms plan executed by actuated units in MuJoCo (`limms simulate --execute`).

    execute.py SCENE.xml EXECUTION.json --report REPORT.json

`limms simulate --execute` writes both inputs into a temporary directory and
runs this script (embedded in the binary) with the pinned `mujoco`
(assets/mujoco/requirements.txt). SCENE.xml is the plan's actuated scene
(`export::mjcf::actuated_scene`: free unit bases, torque-limited motors
`unit<l>/servo<k>`, feet, a mocap carrier per unit). EXECUTION.json holds
what the Rust side computes from the plan, so nothing of the plan is
re-derived here:

    {"knot_times": [τ_0, ...],      # s, the executed clock (retimed to the
                                    #   joint speed limit, as `export --rate`)
     "settle": S,                   # s, run-on after the last knot
     "gains": {"kp", "kd", "ki", "integral_limit"},
     "units": [{"name": "unit0", "torque_limit": τmax, "speed_limit": ω,
                "time": [...],                # reference samples
                "angles": [[θ1..θ6], ...],    # rad, latch gauge
                "base_position": [[x, y, z], ...],
                "base_quaternion": [[w, x, y, z], ...],
                "drive": [[from, to], ...],   # the carrier holds the base
                "grip": {"base": [[from, to], ...], "tip": [...]}}],
     "welds": [{"name", "from", "to", "site1", "site2"}],
     "boxes": [{"name"}]}

What is simulated. The scene starts in keyframe `knot0`, its joint angles
and base poses replaced by the reference at τ_0. Every joint is a servo:
its reference θ_ref(τ) (linear between the samples) is rate-limited to the
joint speed limit, and the motor applies τ = kp·e + kd·ė + ki·∫e with
e = θ_ref − θ, clipped to ±τmax by the motor's control range (the integral
is clipped to ±integral_limit). A weld (a latch) is active from `from` to
`to` (a latch held to the last knot stays on through the settle time); a
drive weld holds a free unit's base on its carrier, which follows the
reference base pose. A foot touches the floor only in its `grip`
intervals, where it is a leg's foot (with the friction the scene gives
it); at other times the unit is held by its latches or its carrier alone,
as the planner's static torques assume. The boxes are free bodies moved only by the welds
that hold them, their contacts and gravity: no wrench is applied.

Contact model: the one of simulate.py (same time step, solref, solimp,
elliptic cones, multi-point collision), for the boxes, floors, plates and
the units' feet. The welds (latches and drives) take the same stiff solref
and solimp: with MuJoCo's default (a 20 ms time constant) a wall latch
holding hardware-lift's lifted arm crept 0.65 m in 1 s; with these it
holds to 2e-5 m.

Output (REPORT.json), measurements only; limms judges them:

    {"engine": {"mujoco_version", "timestep", "solref", "solimp", "cone",
                "multiccd"},
     "boxes": [{"name", "samples": [{"knot", "time", "position", "velocity",
                "tilt"}...], "end": {...}}],
     "welds": [{"name", "gaps": [{"knot", "gap"}...]}],   # site distance, m
     "unstable_at": null or τ,   # when MuJoCo found the motion unstable
     "units": [{"name", "knot_errors": [...], "joints": [{"joint", "max_torque", "saturated",
                "longest_saturation", "longest_from", "max_error"}]}]}

`saturated` is the time the motor's command was at its limit, s;
`longest_saturation` the longest such stretch and `longest_from` its start;
`max_error` the largest |θ_ref − θ|, rad, and `knot_errors` the largest
over the unit's joints at each knot. Exit 0 when the report was
written, 1 on a bad input (message on stderr).
"""

import argparse
import json
import sys

import mujoco
import numpy as np

from simulate import SOLIMP, SOLREF, TIMESTEP, contact_parameters, engine, sample


def ident(m, kind, name):
    i = mujoco.mj_name2id(m, kind, name)
    if i < 0:
        raise KeyError("the scene has no %s %s" % (kind.name[6:].lower(), name))
    return i


def active(intervals, t, end):
    """Whether time t lies in one of the [from, to] intervals (one that
    ends at the last knot stays on to the end)."""
    eps = 0.5 * TIMESTEP
    return any(a - eps <= t and (t < b - eps or b >= end - eps) for a, b in intervals)


class Unit:
    """One unit's servos and its reference."""

    def __init__(self, m, spec):
        self.name = spec["name"]
        self.joints = [ident(m, mujoco.mjtObj.mjOBJ_JOINT, "%s/joint%d" % (self.name, k))
                       for k in range(1, 7)]
        self.qadr = np.array([m.jnt_qposadr[j] for j in self.joints])
        self.vadr = np.array([m.jnt_dofadr[j] for j in self.joints])
        self.act = np.array([ident(m, mujoco.mjtObj.mjOBJ_ACTUATOR, "%s/servo%d" % (self.name, k))
                             for k in range(1, 7)])
        free = ident(m, mujoco.mjtObj.mjOBJ_JOINT, self.name)
        self.base_qadr = m.jnt_qposadr[free]
        self.carrier = m.body_mocapid[ident(m, mujoco.mjtObj.mjOBJ_BODY, self.name + "/carrier")]
        self.drive = ident(m, mujoco.mjtObj.mjOBJ_EQUALITY, "drive:" + self.name)
        self.drive_intervals = spec["drive"]
        self.feet = [(ident(m, mujoco.mjtObj.mjOBJ_GEOM, "%s/foot:%s" % (self.name, end)),
                      spec["grip"][end]) for end in ("base", "tip")]
        self.contype = {g: m.geom_contype[g] for g, _ in self.feet}
        self.tau = float(spec["torque_limit"])
        self.omega = float(spec["speed_limit"])
        self.time = np.array(spec["time"])
        self.angles = np.array(spec["angles"])
        self.base_p = np.array(spec["base_position"])
        self.base_q = np.array(spec["base_quaternion"])
        self.cmd = None
        self.integral = np.zeros(6)
        self.saturated = np.zeros(6)
        self.run_from = [None] * 6
        self.longest = np.zeros(6)
        self.longest_from = np.zeros(6)
        self.max_torque = np.zeros(6)
        self.max_error = np.zeros(6)
        self.knot_errors = []

    def reference(self, t):
        return np.array([np.interp(t, self.time, self.angles[:, k]) for k in range(6)])

    def base(self, t):
        i = int(np.clip(np.searchsorted(self.time, t), 1, len(self.time) - 1))
        a = (t - self.time[i - 1]) / max(self.time[i] - self.time[i - 1], 1e-12)
        a = min(max(a, 0.0), 1.0)
        p = (1 - a) * self.base_p[i - 1] + a * self.base_p[i]
        q0, q1 = self.base_q[i - 1], self.base_q[i]
        if np.dot(q0, q1) < 0:
            q1 = -q1
        q = (1 - a) * q0 + a * q1
        return p, q / np.linalg.norm(q)

    def start(self, m, d, t):
        p, q = self.base(t)
        d.qpos[self.base_qadr:self.base_qadr + 3] = p
        d.qpos[self.base_qadr + 3:self.base_qadr + 7] = q
        d.qpos[self.qadr] = self.reference(t)
        self.cmd = self.reference(t)
        d.mocap_pos[self.carrier] = p
        d.mocap_quat[self.carrier] = q

    def control(self, m, d, t, dt, gains, end):
        p, q = self.base(t)
        d.mocap_pos[self.carrier] = p
        d.mocap_quat[self.carrier] = q
        d.eq_active[self.drive] = int(active(self.drive_intervals, t, end))
        for g, grip in self.feet:
            m.geom_contype[g] = self.contype[g] if active(grip, t, end) else 0
        step = np.clip(self.reference(t) - self.cmd, -self.omega * dt, self.omega * dt)
        self.cmd = self.cmd + step
        rate = step / dt
        e = self.cmd - d.qpos[self.qadr]
        de = rate - d.qvel[self.vadr]
        lim = gains["integral_limit"]
        self.integral = np.clip(self.integral + e * dt, -lim, lim)
        u = gains["kp"] * e + gains["kd"] * de + gains["ki"] * self.integral
        d.ctrl[self.act] = np.clip(u, -self.tau, self.tau)
        sat = np.abs(u) >= self.tau
        self.max_torque = np.maximum(self.max_torque, np.minimum(np.abs(u), self.tau))
        self.max_error = np.maximum(self.max_error, np.abs(e))
        for k in range(6):
            if sat[k]:
                self.saturated[k] += dt
                if self.run_from[k] is None:
                    self.run_from[k] = t
                length = t + dt - self.run_from[k]
                if length > self.longest[k]:
                    self.longest[k], self.longest_from[k] = length, self.run_from[k]
            else:
                self.run_from[k] = None

    def knot(self, d):
        """Records the largest |θ_ref − θ| at a knot."""
        self.knot_errors.append(float(np.max(np.abs(self.cmd - d.qpos[self.qadr]))))

    def report(self):
        return {"name": self.name, "knot_errors": self.knot_errors, "joints": [
            {"joint": k + 1, "max_torque": float(self.max_torque[k]),
             "saturated": float(self.saturated[k]),
             "longest_saturation": float(self.longest[k]),
             "longest_from": float(self.longest_from[k]),
             "max_error": float(self.max_error[k])} for k in range(6)]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scene")
    ap.add_argument("execution")
    ap.add_argument("--report", required=True)
    args = ap.parse_args()
    with open(args.execution) as f:
        spec = json.load(f)
    m = mujoco.MjModel.from_xml_path(args.scene)
    d = mujoco.MjData(m)
    try:
        units = [Unit(m, u) for u in spec["units"]]
        welds = [(w, ident(m, mujoco.mjtObj.mjOBJ_EQUALITY, w["name"]),
                  ident(m, mujoco.mjtObj.mjOBJ_SITE, w["site1"]),
                  ident(m, mujoco.mjtObj.mjOBJ_SITE, w["site2"])) for w in spec["welds"]]
        boxes = []
        for b in spec["boxes"]:
            name = "box:" + b["name"]
            j = ident(m, mujoco.mjtObj.mjOBJ_JOINT, name)
            boxes.append((ident(m, mujoco.mjtObj.mjOBJ_BODY, name), m.jnt_dofadr[j]))
    except KeyError as e:
        print(e.args[0], file=sys.stderr)
        return 1
    knots = spec["knot_times"]
    gains = spec["gains"]
    contact_parameters(m)
    m.eq_solref[:] = SOLREF
    m.eq_solimp[:] = SOLIMP
    mujoco.mj_resetDataKeyframe(m, d, ident(m, mujoco.mjtObj.mjOBJ_KEY, "knot0"))
    d.qvel[:] = 0
    t0, end = knots[0], knots[-1]
    for u in units:
        u.start(m, d, t0)
    d.time = t0

    def switch(t):
        for w, e, _, _ in welds:
            d.eq_active[e] = int(active([(w["from"], w["to"])], t, end))

    for u in units:
        d.eq_active[u.drive] = int(active(u.drive_intervals, t0, end))
    switch(t0)
    mujoco.mj_forward(m, d)
    samples = [[sample(d, b, a, knot=0)] for b, a in boxes]
    gaps = [[] for _ in welds]

    def record_gaps(knot):
        for i, (w, e, s1, s2) in enumerate(welds):
            if d.eq_active[e]:
                gap = float(np.linalg.norm(d.site_xpos[s1] - d.site_xpos[s2]))
                gaps[i].append({"knot": knot, "gap": gap})

    record_gaps(0)
    for u in units:
        u.knot(d)
    stop = end + spec["settle"]
    n = int(round((stop - t0) / TIMESTEP))
    next_knot = 1
    unstable = None
    for i in range(n):
        t = t0 + i * TIMESTEP
        switch(t)
        for u in units:
            u.control(m, d, t, TIMESTEP, gains, end)
        mujoco.mj_step(m, d)
        now = t0 + (i + 1) * TIMESTEP
        if unstable is None and d.warning[mujoco.mjtWarning.mjWARN_BADQACC].number > 0:
            unstable = now
        while next_knot < len(knots) and now >= knots[next_knot] - 0.5 * TIMESTEP:
            for j, (b, a) in enumerate(boxes):
                samples[j].append(sample(d, b, a, knot=next_knot))
            record_gaps(next_knot)
            for u in units:
                u.knot(d)
            next_knot += 1
    report = {"engine": engine(), "boxes": [], "unstable_at": unstable}
    report["welds"] = [{"name": w["name"], "gaps": g} for (w, _, _, _), g in zip(welds, gaps)]
    report["units"] = [u.report() for u in units]
    for j, (b, a) in enumerate(boxes):
        name = spec["boxes"][j]["name"]
        end_state = sample(d, b, a)
        print("box %s: after %.2f s more at %s, speed %.3f m/s"
              % (name, spec["settle"], [round(x, 3) for x in end_state["position"]],
                 float(np.linalg.norm(end_state["velocity"]))))
        report["boxes"].append({"name": name, "samples": samples[j], "end": end_state})
    with open(args.report, "w") as f:
        json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
