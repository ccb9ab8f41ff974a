#!/usr/bin/env python3
"""Physics replay of a limms plan's boxes in MuJoCo (`limms simulate`).

    simulate.py SCENE.xml PLAN.json LOADS.json --report REPORT.json

`limms simulate` writes the three inputs into a temporary directory and runs
this script (embedded in the binary) with the pinned `mujoco`
(assets/mujoco/requirements.txt). SCENE.xml is `limms export --mjcf` of the
plan; LOADS.json holds what the Rust side computes from the plan with the
checker's own helpers, so nothing of the plan's force model is re-derived
here:

    {"durations": [dt_0, ..., dt_{T-2}],   # s, step t = knot t -> t+1
     "settle": S,                           # s, run-on after the last knot
     "boxes": [{"name": ..., "hold_last": bool}, ...],
     "wrenches": [[{"force": f, "moment": m}, ...per box], ...per knot]}

`force` is the net contact force on the box at knot t (N), `moment` the net
moment about its centre (N·m: o × f + latch moment for an arm, (p_foot −
p_box) × f for a leg).

What is simulated. Every latch weld is switched off (eq_active = 0): the
units are kinematic, non-colliding mocap chains, so the boxes move only
under gravity, their contacts (the floor blocks, wall plates, other boxes)
and the applied wrenches. Every box starts in its knot-0 state (keyframe
`knot0`). During step t the wrench of knot t is applied constant, through
`xfrc_applied` at the box's centre of mass (its centre). After the last
knot the simulation runs on for `settle` seconds: with no wrench for a box
whose `hold_last` is false (goal mode `stable`), else holding the last
knot's wrench (goal mode `any`).

Contact model (set here, not in the scene, so the export stays as it is):
time step TIMESTEP; every colliding geom (boxes, floor blocks, wall plates)
with condim 3, the friction the scene gives it (μ =
scenario.limits.friction on boxes, floors and plates alike; MuJoCo takes
the larger of a pair), SOLREF (time constant, damping ratio: a stiff,
overdamped contact) and SOLIMP (impedance 0.95 → 0.99 over 1 mm of
penetration); elliptic friction cones (Coulomb's circle, not MuJoCo's
default pyramid). A box resting under gravity sinks well below 1 mm.
Multi-point convex collision (mjENBL_MULTICCD): the floor blocks are
meshes, and without it MuJoCo touches a box and a mesh at one point, so a
box landing flat pivots on that point and tumbles (a 4.2 m/s landing
inside the friction cone tipped 0.38 rad and slid 4.6 cm); with it a face
on a face gets a contact patch of up to four points, as a rigid box has.

Output (REPORT.json), measurements only; `limms simulate` judges them:

    {"engine": {"mujoco_version", "timestep", "solref", "solimp", "cone",
                "multiccd"},
     "boxes": [{"name", "samples": [{"knot", "time", "position",
                "velocity", "tilt"}...], "end": {"time", "position",
                "velocity", "tilt"}}]}

`tilt` is the angle (rad) between the box's z axis and the world's.
Exit 0 when the report was written, 1 on a bad input (message on stderr).
"""

import argparse
import json
import math
import sys

import mujoco
import numpy as np

TIMESTEP = 1e-4  # s
# Contact time constant (s, ≥ 2 TIMESTEP) and damping ratio: a stiff,
# overdamped floor, close to the planner's rigid one that stops a landing
# without restitution. MuJoCo's default-like 5 ms contact stores a resting
# box's weight and gives it back at lift-off as g·τ ≈ 2 cm/s of extra rise:
# the fixtures' boxes drifted 2 cm per carried second with it (0.3 mm now).
SOLREF = (2e-4, 2.0)
SOLIMP = (0.95, 0.99, 0.001, 0.5, 2.0)  # impedance from 0.95 to 0.99 over 1 mm


def contact_parameters(m):
    """Stiff, condim-3, elliptic-cone contacts of the boxes (see the module doc)."""
    m.opt.timestep = TIMESTEP
    m.opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    m.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_MULTICCD
    for g in range(m.ngeom):
        if m.geom_contype[g] or m.geom_conaffinity[g]:
            m.geom_condim[g] = 3
            m.geom_solref[g] = SOLREF
            m.geom_solimp[g] = SOLIMP


def engine():
    """The engine and contact model a report was measured with."""
    return {"mujoco_version": mujoco.__version__, "timestep": TIMESTEP,
            "solref": list(SOLREF), "solimp": list(SOLIMP), "cone": "elliptic",
            "multiccd": True}


def tilt(d, b):
    """Angle between body b's z axis and the world z axis, rad."""
    z = d.xmat[b].reshape(3, 3)[2, 2]
    return float(math.acos(max(-1.0, min(1.0, z))))


def sample(d, b, qvel_adr, **extra):
    v = d.qvel[qvel_adr : qvel_adr + 3]
    out = dict(extra)
    out.update({"time": float(d.time), "position": d.xpos[b].tolist(),
                "velocity": [float(x) for x in v], "tilt": tilt(d, b)})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scene")
    ap.add_argument("plan")
    ap.add_argument("loads")
    ap.add_argument("--report", required=True)
    args = ap.parse_args()
    with open(args.plan) as f:
        plan = json.load(f)
    with open(args.loads) as f:
        loads = json.load(f)
    steps = plan["steps"]
    m = mujoco.MjModel.from_xml_path(args.scene)
    d = mujoco.MjData(m)
    boxes = []
    for spec in loads["boxes"]:
        name = "box:" + spec["name"]
        b = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)
        j = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT, name)
        if b < 0 or j < 0:
            print("the scene has no body/joint %s" % name, file=sys.stderr)
            return 1
        boxes.append((b, m.jnt_dofadr[j]))
    if len(loads["wrenches"]) != len(steps) or len(loads["durations"]) != len(steps) - 1:
        print("LOADS.json does not match the plan's %d knots" % len(steps), file=sys.stderr)
        return 1
    contact_parameters(m)
    key = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "knot0")
    mujoco.mj_resetDataKeyframe(m, d, key)
    d.eq_active[:] = 0
    d.time = steps[0]["time"]
    mujoco.mj_forward(m, d)
    samples = [[sample(d, b, a, knot=0)] for b, a in boxes]

    def apply(t, hold=None):
        d.xfrc_applied[:] = 0
        for i, (b, _) in enumerate(boxes):
            if hold is None or hold[i]:
                w = loads["wrenches"][t][i]
                d.xfrc_applied[b, :3] = w["force"]
                d.xfrc_applied[b, 3:] = w["moment"]

    def run(seconds):
        for _ in range(int(round(seconds / TIMESTEP))):
            mujoco.mj_step(m, d)

    for t, dt in enumerate(loads["durations"]):
        apply(t)
        run(dt)
        for i, (b, a) in enumerate(boxes):
            samples[i].append(sample(d, b, a, knot=t + 1))
    apply(len(steps) - 1, hold=[s["hold_last"] for s in loads["boxes"]])
    run(loads["settle"])
    report = {"engine": engine(), "boxes": []}
    for i, (b, a) in enumerate(boxes):
        name = loads["boxes"][i]["name"]
        end = sample(d, b, a)
        worst, at = 0.0, 0
        for s in samples[i]:
            e = float(np.linalg.norm(np.subtract(s["position"], steps[s["knot"]]["boxes"][i]["position"])))
            if e > worst:
                worst, at = e, s["knot"]
        print("box %s: worst deviation from the plan %.4f m (knot %d); after %.2f s more: at %s, "
              "speed %.3f m/s" % (name, worst, at, loads["settle"],
                                  [round(x, 3) for x in end["position"]],
                                  float(np.linalg.norm(end["velocity"]))))
        report["boxes"].append({"name": name, "samples": samples[i], "end": end})
    with open(args.report, "w") as f:
        json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
