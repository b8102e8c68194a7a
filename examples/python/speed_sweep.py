#!/usr/bin/env python3
"""Speed sweep: simulate problems/params/hand.yaml with the osc-closed controller at a few commanded speeds, plot
the mean speed against the command and the stance roll/pitch RMS against speed, and print a table.

  PYTHONPATH=build/python python3 examples/python/speed_sweep.py [--speeds 1.0 1.5 2.0] [--duration 10] [--out PNG]

Every number comes from gaittune.simulate's summary (the dict of `gaittune simulate`'s summary.json)."""
import argparse
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]  # the repository: examples/python/ is two levels down
try:
    import gaittune
except ImportError:  # not on PYTHONPATH: the default build folder's module
    sys.path.insert(0, str(ROOT / "build" / "python"))
    import gaittune

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--speeds", type=float, nargs="+", default=[1.0, 1.5, 2.0], help="commanded speeds (m/s)")
    ap.add_argument("--duration", type=float, default=10.0, help="simulated seconds per speed")
    ap.add_argument("--out", default="speed_sweep.png", help="the plot (PNG)")
    args = ap.parse_args()

    robot = gaittune.Robot.load(str(ROOT / "models" / "quadruped.urdf"))
    params = gaittune.ControllerParams.load(str(ROOT / "problems" / "params" / "hand.yaml"))

    rows = []
    print(f"{'cmd m/s':>8} {'mean m/s':>9} {'roll RMS deg':>13} {'pitch RMS deg':>14} {'survived s':>11}  fell")
    for speed in args.speeds:
        summary, _ = gaittune.simulate(robot, params, controller="osc-closed", speed=speed, duration=args.duration)
        rows.append(summary)
        print(f"{speed:8.2f} {summary['mean_speed_x']:9.3f} {summary['stance_roll_rms_deg']:13.3f} "
              f"{summary['stance_pitch_rms_deg']:14.3f} {summary['survived_s']:11.2f}  {summary['fell']}")

    cmd = [r["commanded_speed_m_s"] for r in rows]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    ax1.plot(cmd, [r["mean_speed_x"] for r in rows], "o-", label="mean speed")
    ax1.plot(cmd, cmd, "k--", lw=0.8, label="command")
    ax1.set(xlabel="commanded speed (m/s)", ylabel="mean forward speed (m/s)", title="speed tracking")
    ax1.legend()
    ax2.plot(cmd, [r["stance_roll_rms_deg"] for r in rows], "o-", label="roll")
    ax2.plot(cmd, [r["stance_pitch_rms_deg"] for r in rows], "s-", label="pitch")
    ax2.set(xlabel="commanded speed (m/s)", ylabel="stance RMS (deg)", title="stance roll / pitch")
    ax2.legend()
    fig.suptitle(f"hand.yaml, osc-closed, {args.duration:g} s per speed")
    fig.savefig(args.out, dpi=100)

    out = pathlib.Path(args.out)
    if not out.is_file() or out.stat().st_size == 0:
        sys.exit(f"speed_sweep: {out} was not written")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
