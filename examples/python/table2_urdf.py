#!/usr/bin/env python3
"""Table 2 from Python: a robot from its URDF, the closed-chain operational-space quantities of its torso (Lambda~,
J~^T, b~) from the recursive O(n) algorithm (paper Tables 1+2), checked against the closed form (Eqs. 17-26) on
the stand pose with the base moving and every set of stance feet pinned; prints the max relative difference.

  PYTHONPATH=build/python python3 examples/python/table2_urdf.py [ROBOT.urdf] [--tol 1e-5]

ROBOT.urdf defaults to models/quadruped.urdf; its robot YAML (feet, stand pose) is the one beside it, as
`gaittune simulate --model` reads it. Exits 1 when a difference exceeds --tol (docs/dynamics.md's bound: the big
ground mass of Eq. 58 makes the recursive closed chain an approximation, about sqrt(machine epsilon))."""
import argparse
import itertools
import pathlib
import sys

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]  # the repository: examples/python/ is two levels down
try:
    import gaittune
except ImportError:  # not on PYTHONPATH: the default build folder's module
    sys.path.insert(0, str(ROOT / "build" / "python"))
    import gaittune


def rel(a, b):
    return np.linalg.norm(a - b) / max(np.linalg.norm(b), 1e-300)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("urdf", nargs="?", default=str(ROOT / "models" / "quadruped.urdf"), help="the robot's URDF")
    ap.add_argument("--tol", type=float, default=1e-5, help="largest relative difference accepted")
    args = ap.parse_args()

    robot = gaittune.Robot.load(args.urdf)
    # The stand pose: base upright (its height does not enter the dynamics), joints at the YAML's stand angles.
    q = np.concatenate([[0.0, 0.0, 0.6, 1.0, 0.0, 0.0, 0.0], robot.stand_pose])
    # A moving stance: the base translating and turning a little (base frame, README "Conventions").
    v0 = np.zeros(robot.nv)
    v0[:6] = [0.05, -0.1, 0.08, 0.6, 0.1, -0.05]
    print(f"{pathlib.Path(args.urdf).name}: {robot.mass:.2f} kg, nv = {robot.nv}, feet {', '.join(robot.feet)}")
    print(f"{'pinned feet':<28} {'Lambda~':>9} {'J~^T':>9} {'b~':>9}")

    worst = 0.0
    # every proper subset of the feet: one foot, the trot's pairs, three feet, ... (all feet pinned leave the
    # torso no motion on most robots)
    for k in range(1, len(robot.feet)):
        for contacts in map(list, itertools.combinations(robot.feet, k)):
            v = gaittune.pin_contacts(robot, q, v0, contacts)  # stance joint rates: those feet at rest
            speed = gaittune.max_contact_speed(robot, q, v, contacts)
            if speed > 1e-9:
                sys.exit(f"table2_urdf: the feet {contacts} cannot be pinned (contact speed {speed:.3g} m/s)")
            rec = gaittune.osc_closed_recursive(robot, q, v, contacts)  # Table 2, ground mass of Eq. 58
            cf = gaittune.osc_closed_closed_form(robot, q, v, contacts)  # the exact constraint
            d = [rel(rec[key], cf[key]) for key in ("Lambda", "JtildeT", "b")]
            worst = max(worst, *d)
            print(f"{' '.join(contacts):<28} {d[0]:9.2e} {d[1]:9.2e} {d[2]:9.2e}")

    print(f"max relative difference {worst:.3e} (tolerance {args.tol:g})")
    if not worst <= args.tol:  # a NaN fails too
        sys.exit(1)


if __name__ == "__main__":
    main()
