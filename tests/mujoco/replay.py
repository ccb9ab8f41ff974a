#!/usr/bin/env python3
"""Replays limms' MuJoCo export of a plan and checks it against plan.json.

    replay.py SCENE.xml PLAN.json [--report REPORT.json]

Run by tests/integration/mujoco.rs in a venv with the pinned `mujoco` (requirements.txt).
It checks, and exits 1 if any check fails:

1. the MJCF compiles, with one keyframe `knot<t>` per plan knot at its time;
2. at every keyframe (with `eq_active` set from the latch-schedule numerics):
   every unit frame origin and link axis and every box centre is the plan's;
   the active welds are exactly the plan's connections at that knot, and
   their residuals are zero; every latched end sits on what it latches to
   (a wall anchor, a box face centre, another unit's end) with its end link
   pointing into it: within END_TOL (m) and AXIS_TOL (rad);
3. every free flight of a box (knots where the plan says `free`) simulated
   by MuJoCo physics from the plan's state at the first free knot, latches
   off (the units do not collide): at the next knot the box is where the
   plan says; when that knot is `stable`, the box's first contact is with
   the floor the plan lands it on, at the plan's landing point.

Flight tolerance. Between knots a free box feels gravity only, and the
plan integrates it with the trapezoid rule, p' = p + (v + v')/2 dt, which
is exact for constant acceleration: its knots lie on the true parabola
(to the checker's 1e-6). MuJoCo's semi-implicit Euler with step h drops
the box by an extra g h T / 2 after a flight of T seconds, and a contact is
seen up to one step late, |v| h further along. The bound asserted is
1 mm + |v| h + g h T / 2 with h = FLIGHT_STEP; the distances are reported.

The JSON report lists the measured errors (tests/integration/mujoco.rs reads it).
"""

import argparse
import json
import math
import sys

import mujoco
import numpy as np

END_TOL = 1e-3  # m: latched end to its anchor, frame origins, box centres
AXIS_TOL = 1e-3  # rad: link axes, latched end direction
WELD_TOL = 1e-3  # weld residual (m for the position rows)
FLIGHT_STEP = 1e-4  # s: time step of the flight simulations
FACE_NORMALS = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0)]
FACE_NAMES = ["+x", "-x", "+y", "-y"]
LINKS = 7


class Checks:
    """Collects failures instead of stopping at the first."""

    def __init__(self):
        self.failures = []

    def require(self, ok, message):
        if not ok:
            self.failures.append(message)
        return ok


def angle(a, b):
    """Angle between two directions, rad."""
    return math.atan2(float(np.linalg.norm(np.cross(a, b))), float(np.dot(a, b)))


def end_name(end):
    return "base" if end == "base" else "tip"


def target_name(scenario, to):
    kind = to["kind"]
    if kind == "wall_anchor":
        return "anchor:" + scenario["anchors"][to["anchor"]]["name"]
    if kind == "box_anchor":
        return "box:%s/%s" % (scenario["boxes"][to["box"]]["name"], FACE_NAMES[to["face"]])
    return "unit%d.%s" % (to["unit"], to["end"])


def connection_names(plan, t):
    """The plan's connections at knot t as `unit<l>.<end>~<target>`, a
    unit-unit connection once (from the lower (unit, end))."""
    out = set()
    order = {"base": 0, "tip": 1}
    for l, u in enumerate(plan["steps"][t]["units"]):
        for c in u["connections"]:
            to = c["to"]
            if to["kind"] == "unit" and (to["unit"], order[to["end"]]) < (l, order[c["end"]]):
                continue
            out.add("unit%d.%s~%s" % (l, c["end"], target_name(plan["scenario"], to)))
    return out


def site(m, d, name):
    i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, name)
    if i < 0:
        raise KeyError("no site " + name)
    return d.site_xpos[i].copy(), d.site_xmat[i].reshape(3, 3).copy()


def body(m, d, name):
    i = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_BODY, name)
    if i < 0:
        raise KeyError("no body " + name)
    return d.xpos[i].copy(), d.xmat[i].reshape(3, 3).copy()


def outward(xmat, end):
    """Outward direction of an end: -x of the base frame, +x of the tip's."""
    return -xmat[:, 0] if end == "base" else xmat[:, 0]


def schedule(m):
    """Latch welds: list of (eq id, name after `latch<i>:`, activity per key)."""
    numerics = {}
    for i in range(m.nnumeric):
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_NUMERIC, i)
        a, n = m.numeric_adr[i], m.numeric_size[i]
        numerics[name] = m.numeric_data[a : a + n].copy()
    out = []
    for e in range(m.neq):
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_EQUALITY, e)
        out.append((e, name.split(":", 1)[1], numerics[name]))
    return out


def pose_key(m, d, welds, k):
    """Keyframe k with the welds of its latch schedule active."""
    mujoco.mj_resetDataKeyframe(m, d, k)
    for e, _, active in welds:
        d.eq_active[e] = int(active[k] > 0.5)
    mujoco.mj_forward(m, d)


def check_keyframes(m, d, plan, checks, report):
    steps, sc = plan["steps"], plan["scenario"]
    welds = schedule(m)
    worst = {"frame_position": 0.0, "link_axis": 0.0, "box_position": 0.0,
             "end_position": 0.0, "end_axis": 0.0, "weld_residual": 0.0}
    latched = 0
    for t, step in enumerate(steps):
        k = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "knot%d" % t)
        if not checks.require(k >= 0, "no keyframe knot%d" % t):
            continue
        checks.require(abs(m.key_time[k] - step["time"]) < 1e-9,
                       "knot%d: key time %g vs plan %g" % (t, m.key_time[k], step["time"]))
        pose_key(m, d, welds, k)
        for l, u in enumerate(step["units"]):
            for j, f in enumerate(u["frames"]):
                if j < LINKS:
                    p, r = body(m, d, "unit%d" % l if j == 0 else "unit%d/link%d" % (l, j))
                else:
                    p, r = site(m, d, "unit%d/tip" % l)
                worst["frame_position"] = max(worst["frame_position"],
                                              float(np.linalg.norm(p - f["position"])))
                x_plan = np.array(f["rotation"])[:, 0]
                worst["link_axis"] = max(worst["link_axis"], angle(r[:, 0], x_plan))
        for b, bs in enumerate(step["boxes"]):
            p, _ = body(m, d, "box:" + sc["boxes"][b]["name"])
            worst["box_position"] = max(worst["box_position"],
                                        float(np.linalg.norm(p - bs["position"])))
        # Latched ends on what they latch to.
        for l, u in enumerate(step["units"]):
            for c in u["connections"]:
                p, r = site(m, d, "unit%d/%s" % (l, end_name(c["end"])))
                out = outward(r, c["end"])
                to = c["to"]
                if to["kind"] == "wall_anchor":
                    a = sc["anchors"][to["anchor"]]
                    goal, into = np.array(a["position"]), -np.array(a["normal"], float)
                elif to["kind"] == "box_anchor":
                    bx = sc["boxes"][to["box"]]
                    n = np.array(FACE_NORMALS[to["face"]], float)
                    goal = np.array(step["boxes"][to["box"]]["position"]) + n * np.array(bx["size"]) / 2
                    into = -n
                else:
                    q, rq = site(m, d, "unit%d/%s" % (to["unit"], end_name(to["end"])))
                    goal, into = q, -outward(rq, to["end"])
                e_p, e_a = float(np.linalg.norm(p - goal)), angle(out, into)
                worst["end_position"] = max(worst["end_position"], e_p)
                worst["end_axis"] = max(worst["end_axis"], e_a)
                latched += 1
                checks.require(e_p <= END_TOL and e_a <= AXIS_TOL,
                               "knot %d unit %d %s on %s: %.3g m, %.3g rad off"
                               % (t, l, c["end"], target_name(sc, to), e_p, e_a))
        # The schedule is the plan's connections, and the active welds hold.
        active = {name for _, name, act in welds if act[k] > 0.5}
        expected = connection_names(plan, t)
        checks.require(active == expected, "knot %d: active welds %s, plan connections %s"
                       % (t, sorted(active), sorted(expected)))
        rows = [i for i in range(d.nefc)
                if d.efc_type[i] == mujoco.mjtConstraint.mjCNSTR_EQUALITY]
        if rows:
            worst["weld_residual"] = max(worst["weld_residual"],
                                         float(np.max(np.abs(d.efc_pos[rows]))))
    for key, tol in [("frame_position", END_TOL), ("link_axis", AXIS_TOL),
                     ("box_position", END_TOL), ("weld_residual", WELD_TOL)]:
        checks.require(worst[key] <= tol, "largest %s error %.3g > %g" % (key, worst[key], tol))
    report["keyframes"] = len(steps)
    report["latched_end_checks"] = latched
    report["welds"] = len(welds)
    report["worst"] = worst


def flights(plan):
    """(box, first free knot a, next knot e) for every run of free knots."""
    steps = plan["steps"]
    out = []
    for b in range(len(plan["scenario"]["boxes"])):
        t = 0
        while t < len(steps):
            if steps[t]["boxes"][b]["mode"] == "free":
                a = t
                while t < len(steps) and steps[t]["boxes"][b]["mode"] == "free":
                    t += 1
                if t < len(steps):
                    out.append((b, a, t))
            else:
                t += 1
    return out


def box_contacts(m, d, geom):
    """Names of the geoms the box geom touches."""
    names = []
    for i in range(d.ncon):
        c = d.contact[i]
        if geom in (c.geom1, c.geom2):
            other = c.geom2 if c.geom1 == geom else c.geom1
            names.append(mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, other))
    return names


def check_flights(m, d, plan, checks, report):
    steps, sc = plan["steps"], plan["scenario"]
    g = sc["limits"]["gravity"]
    m.opt.timestep = FLIGHT_STEP
    out = []
    for b, a, e in flights(plan):
        name = "box:" + sc["boxes"][b]["name"]
        geom = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, name)
        mujoco.mj_resetDataKeyframe(m, d, mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, "knot%d" % a))
        d.eq_active[:] = 0
        mujoco.mj_forward(m, d)
        t0, t1 = steps[a]["time"], steps[e]["time"]
        v = np.array(steps[a]["boxes"][b]["velocity"])
        speed = float(np.linalg.norm(v)) + g * (t1 - t0)
        tol = 1e-3 + speed * FLIGHT_STEP + 0.5 * g * FLIGHT_STEP * (t1 - t0)
        target = np.array(steps[e]["boxes"][b]["position"])
        landing = steps[e]["boxes"][b]["mode"] == "stable"
        rec = {"box": sc["boxes"][b]["name"], "from_knot": a, "to_knot": e,
               "kind": "landing" if landing else "flight", "plan_position": target.tolist(),
               "tolerance": tol}
        if landing:
            # Until the first contact (bounded by twice the planned flight).
            limit = int(round(2 * (t1 - t0) / FLIGHT_STEP)) + 10
            touched = []
            for _ in range(limit):
                mujoco.mj_step(m, d)
                touched = box_contacts(m, d, geom)
                if touched:
                    break
            p = d.xpos[m.geom_bodyid[geom]].copy()
            floor = "floor:" + steps[e]["boxes"][b]["region"]
            rec.update({"mujoco_position": p.tolist(), "mujoco_time": d.time,
                        "plan_time": t1, "contact": touched})
            checks.require(touched == [floor] if touched else False,
                           "box %s from knot %d: first contact %s, plan lands it on %s"
                           % (rec["box"], a, touched, floor))
            # After the landing (informational): the plan stops the box at
            # once; MuJoCo's box slides on with friction.
            for _ in range(int(round(1.0 / FLIGHT_STEP))):
                mujoco.mj_step(m, d)
            rec["mujoco_position_1s_after_contact"] = d.xpos[m.geom_bodyid[geom]].tolist()
        else:
            for _ in range(int(round((t1 - t0) / FLIGHT_STEP))):
                mujoco.mj_step(m, d)
            p = d.xpos[m.geom_bodyid[geom]].copy()
            rec.update({"mujoco_position": p.tolist(), "mujoco_time": d.time})
        rec["distance"] = float(np.linalg.norm(p - target))
        checks.require(rec["distance"] <= tol, "box %s %s from knot %d to %d: MuJoCo %s vs plan %s: "
                       "%.3g m > %.3g m" % (rec["box"], rec["kind"], a, e, p.tolist(),
                                            target.tolist(), rec["distance"], tol))
        out.append(rec)
    report["flights"] = out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("scene")
    ap.add_argument("plan")
    ap.add_argument("--report")
    args = ap.parse_args()
    with open(args.plan) as f:
        plan = json.load(f)
    checks = Checks()
    m = mujoco.MjModel.from_xml_path(args.scene)
    d = mujoco.MjData(m)
    report = {"mujoco_version": mujoco.__version__}
    checks.require(m.nkey == len(plan["steps"]),
                   "%d keyframes for %d knots" % (m.nkey, len(plan["steps"])))
    check_keyframes(m, d, plan, checks, report)
    check_flights(m, d, plan, checks, report)
    report["failures"] = checks.failures
    w = report["worst"]
    print("MuJoCo %s: %d keyframes, %d welds, %d latched-end checks" % (
        report["mujoco_version"], report["keyframes"], report["welds"], report["latched_end_checks"]))
    print("worst: end position %.3g m, end axis %.3g rad, frame position %.3g m, link axis %.3g rad, "
          "box position %.3g m, weld residual %.3g" % (w["end_position"], w["end_axis"],
                                                    w["frame_position"], w["link_axis"],
                                                    w["box_position"], w["weld_residual"]))
    for r in report["flights"]:
        extra = ""
        if r["kind"] == "landing":
            extra = " (t = %.4f s vs plan %.4f s, contact %s; 1 s later at %s)" % (
                r["mujoco_time"], r["plan_time"], r["contact"],
                [round(x, 3) for x in r["mujoco_position_1s_after_contact"]])
        print("box %s %s knots %d -> %d: MuJoCo vs plan %.3f mm (tolerance %.3f mm)%s" % (
            r["box"], r["kind"], r["from_knot"], r["to_knot"], r["distance"] * 1e3,
            r["tolerance"] * 1e3, extra))
    if args.report:
        with open(args.report, "w") as f:
            json.dump(report, f, indent=1)
    for msg in checks.failures:
        print("FAIL: " + msg, file=sys.stderr)
    return 1 if checks.failures else 0


if __name__ == "__main__":
    sys.exit(main())
