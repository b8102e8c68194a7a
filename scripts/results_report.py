#!/usr/bin/env python3
"""docs/results.md and docs/results.json from what scripts/results.sh's runs wrote (its --work folder).

Every number comes from a file a gaittune verb wrote; none is typed here. Timing figures (wall seconds, real-time
factors, nanoseconds) go only into rows and sections whose name says "time", so two runs differ only there.
"""
import argparse
import csv
import glob
import json
import sqlite3
import math
import os
import re
import sys


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def sig(v, digits=4):
    """A number for people: 4 significant digits; None and NaN say so."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "not measured"
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, int):
        return str(v)
    return f"{v:.{digits}g}"


def table(rows, head):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def replays(d):
    """The nominal and the perturbed replays of a tuned best."""
    nominal = load(os.path.join(d, "replay_nominal", "summary.json"))
    seeds = []
    for p in sorted(glob.glob(os.path.join(d, "replay_seed*", "summary.json")),
                    key=lambda p: int(re.search(r"seed(\d+)", p).group(1))):
        s = load(p)
        if s is not None:
            seeds.append(s)
    return nominal, seeds


def tune_time(log):
    try:
        with open(log) as f:
            m = re.search(r"tune: (\d+) calls .* in ([0-9.e+]+) s", f.read())
        return (int(m.group(1)), float(m.group(2))) if m else (None, None)
    except OSError:
        return None, None


def first_feasible(d):
    try:
        with open(os.path.join(d, "convergence.csv")) as f:
            for r in csv.DictReader(f):
                if r["feasible"] == "1":
                    return int(r["call"])
    except OSError:
        pass
    return None


def tuned_section(work, name):
    d = os.path.join(work, name)
    top = load(os.path.join(d, "study_top.json"))
    if not top or not top.get("evaluations"):
        return None
    best = top["evaluations"][0]
    cyc = load(os.path.join(d, "cycle.json.out")) or {}
    nominal, seeds = replays(d)
    calls, wall = tune_time(os.path.join(work, name + ".tune.log"))
    r = {
        "problem": top.get("problem"),
        "calls": calls,
        "best_evaluation": best.get("evaluation"),
        "first_feasible_call": first_feasible(d),
        "objective": best.get("objective"),
        "feasible": best.get("feasible"),
        "stable_cycle": cyc.get("stable"),
        "max_multiplier": cyc.get("max_multiplier_magnitude"),
        "decay_measured": (cyc.get("decay") or {}).get("measured_rate"),
        "decay_predicted": (cyc.get("decay") or {}).get("linear_prediction_rate"),
        "perturbed_runs": len(seeds),
        "perturbed_survived": sum(1 for s in seeds if not s.get("fell", True)),
        "time": {"tune_wall_s": wall},
    }
    if nominal:
        for k in ("duration_s", "fell", "mean_speed_x", "commanded_speed_m_s", "stance_roll_err_rms_deg",
                  "stance_pitch_err_rms_deg", "steps", "touchdown_spread_mean_ms", "cost_of_transport",
                  "torque_saturation_fraction", "velocity_limit_fraction"):
            r["replay_" + k] = nominal.get(k)
    rob = load(os.path.join(d, "robustness", "robustness.json"))
    if rob:
        r["robustness"] = [{"kind": k["kind"], "limit": k.get("limit"), "unit": k.get("unit"),
                            "limit_deg": k.get("limit_deg"), "survived_max": k.get("survived_max")}
                           for k in rob.get("kinds", [])]
    return r


def stage_verdict(st):
    """Why a stage is not a stable, robust trot (empty when it is one)."""
    why = []
    if not st["feasible"]:
        why.append("infeasible")
    if not st.get("cycle"):
        why.append("no cycle")
    elif not st["stable_cycle"]:
        why.append(f"unstable cycle ({sig(st['max_multiplier'])})")
    if st.get("replay_fell", True):
        why.append("replay fell")
    if not st["perturbed_runs"]:
        why.append("no perturbed replays")
    elif st["perturbed_survived"] != st["perturbed_runs"]:
        why.append(f"{st['perturbed_survived']}/{st['perturbed_runs']} perturbed")
    return ", ".join(why)


def staged_section(d):
    """A robot through scripts/robot_pipeline.sh (its --work folder d): per stage of the top-speed tune its best,
    full cycle analysis and replays."""
    gains = load(os.path.join(d, "tune", "gains.json"))  # gaittune export --format json
    if not gains:
        return None
    calls, wall = tune_time(os.path.join(d, "tune.log"))
    stages = []
    for k, (speed, feasible) in enumerate(zip(gains["speeds_m_s"], gains["feasible"])):
        cyc = load(os.path.join(d, "tune", f"cycle_{k}.json.out")) or {}
        nominal, seeds = replays(os.path.join(d, "tune", f"replay_{k}"))
        row = {"speed_m_s": speed, "feasible": feasible, "cycle": cyc.get("cycle"), "stable_cycle": cyc.get("stable"),
               "max_multiplier": cyc.get("max_multiplier_magnitude"),
               "stance_section": cyc.get("stance_section"),
               "perturbed_runs": len(seeds), "perturbed_survived": sum(1 for x in seeds if not x.get("fell", True)),
               "replay_duration_s": (nominal or {}).get("duration_s")}
        for key in ("fell", "mean_speed_x", "stance_roll_err_rms_deg", "stance_pitch_err_rms_deg",
                    "torque_saturation_fraction", "velocity_limit_fraction"):
            row["replay_" + key] = (nominal or {}).get(key)
        stages.append(row)
    good = [st for st in stages if not stage_verdict(st)]
    ladder, top = "", None  # problem init's words on where the stages start, and the climb's top speed
    try:
        with open(os.path.join(d, "problem.log")) as f:
            log = f.read().splitlines()
        ladder = " ".join(ln.strip().replace("problem init: ", "") for ln in log if "stages start" in ln)
        m = re.search(r"up to ([0-9.e+]+) m/s", "\n".join(log))
        top = float(m.group(1)) if m else None
    except OSError:
        pass
    check = load(os.path.join(d, "check.json")) or {}
    untuned = []  # stop_at_infeasible: the stages above the first infeasible one (tune's brief report)
    try:
        with open(os.path.join(d, "tune.log")) as f:
            m = re.search(r"not tuned \(stop_at_infeasible[^)]*\): ([0-9.e+, -]+) m/s", f.read())
        untuned = [float(v) for v in m.group(1).split(",")] if m else []
    except OSError:
        pass
    return {"stages": stages, "calls": calls, "time": {"tune_wall_s": wall}, "ladder": ladder, "ladder_top_m_s": top,
            "untuned_m_s": untuned,
            "robot": gains["provenance"]["problem"], "mass_kg": check.get("mass_kg"),
            "top_stable_speed_m_s": max((st["speed_m_s"] for st in good), default=None)}


def replays_ran(stages):
    """What robot_pipeline.sh ran per stage (its --replay, --seeds), read from the first stage's replays."""
    first = stages[0] if stages else {}
    return sig(first.get("replay_duration_s") or 30), first.get("perturbed_runs") or 10


def untuned_list(speeds):
    if len(speeds) <= 3:
        return ", ".join(sig(v) for v in speeds) + " m/s"
    return f"{len(speeds)} stages, {sig(speeds[0])} to {sig(speeds[-1])} m/s"


def staged_md(title, anchor, r, command):
    if r is None:
        return f"## {title}\n<a id=\"{anchor}\"></a>\n\nNot measured in this run.\n"
    rows = []
    for st in r["stages"]:
        cyc = "no cycle" if not st.get("cycle") else \
            f"{'stable' if st['stable_cycle'] else 'unstable'}, {sig(st['max_multiplier'])}" + \
            (" (walking)" if st.get("stance_section") else "")
        rows.append([sig(st["speed_m_s"]), "yes" if st["feasible"] else "**no**", cyc,
                     f"{sig(st['replay_mean_speed_x'])}{' (fell)' if st.get('replay_fell') else ''}",
                     f"{sig(st['replay_stance_roll_err_rms_deg'])} / {sig(st['replay_stance_pitch_err_rms_deg'])}",
                     f"{st['perturbed_survived']}/{st['perturbed_runs']}"])
    top = r["top_stable_speed_m_s"]
    dur, runs = replays_ran(r["stages"])
    md = f"## {title}\n<a id=\"{anchor}\"></a>\n\n`{command}`, then per stage `gaittune cycle --stage K`, " \
         f"`gaittune replay --stage K --duration {dur}` unperturbed and with `--perturb-seed 1..{runs}`. " \
         f"{r['ladder'].capitalize() + '. ' if r['ladder'] else ''}" \
         f"Tune: {sig(r['calls'])} evaluations in {sig(r['time']['tune_wall_s'])} s wall (time).\n\n" + \
         table(rows, ["stage (m/s)", "feasible", "cycle, max \\|λ\\|", f"{dur} s replay v_x (m/s)",
                      "stance roll / pitch RMS (°)", "perturbed survive"]) + "\n\n" + \
         (f"Not tuned: {untuned_list(r['untuned_m_s'])} (the climb stops at its first infeasible stage, "
          f"`stop_at_infeasible`).\n\n" if r.get("untuned_m_s") else "") + \
         (f"The fastest stable, robust trot (feasible, a stable cycle, every replay standing): **{sig(top)} m/s**.\n"
          if top is not None else "No stage is a stable, robust trot (feasible, a stable cycle, every replay standing).\n")
    return md


def tuned_md(title, anchor, r, command):
    if r is None:
        return f"## {title}\n<a id=\"{anchor}\"></a>\n\nNot measured in this run.\n"
    rows = [
        ["tuned", f"best at evaluation {r['best_evaluation']} of {sig(r['calls'])}, first feasible at "
                  f"{sig(r['first_feasible_call'])}; objective {sig(r['objective'])}, "
                  f"{'feasible' if r['feasible'] else 'INFEASIBLE'}"],
        ["limit cycle", f"{'stable' if r['stable_cycle'] else 'not stable'}, max \\|λ\\| {sig(r['max_multiplier'])}; "
                        f"decay per stride {sig(r['decay_measured'])} measured, {sig(r['decay_predicted'])} predicted"],
        [f"{sig(r.get('replay_duration_s'))} s replay",
         f"{sig(r.get('replay_mean_speed_x'))} m/s of {sig(r.get('replay_commanded_speed_m_s'))}; stance roll / pitch "
         f"tracking RMS {sig(r.get('replay_stance_roll_err_rms_deg'))}° / {sig(r.get('replay_stance_pitch_err_rms_deg'))}°"
         f"{' (fell)' if r.get('replay_fell') else ''}; pairs land {sig(r.get('replay_touchdown_spread_mean_ms'))} ms "
         f"apart; cost of transport {sig(r.get('replay_cost_of_transport'))}"],
        ["perturbed starts", f"{r['perturbed_survived']} of {r['perturbed_runs']} replays of "
                             f"{sig(r.get('replay_duration_s'))} s survive"],
        ["tune time", f"{sig(r['time']['tune_wall_s'])} s wall"],
    ]
    md = f"## {title}\n<a id=\"{anchor}\"></a>\n\n`{command}`, then `gaittune cycle`, `gaittune replay --duration 30` " \
         f"unperturbed and with `--perturb-seed 1..10`.\n\n" + table(rows, ["", "measured"]) + "\n"
    if r.get("robustness"):
        rows = []
        for k in r["robustness"]:
            lim = ("≥ " if k["survived_max"] else "") + sig(k["limit"])
            extra = f" ({sig(k['limit_deg'])}°)" if k.get("limit_deg") is not None else ""
            rows.append([k["kind"], lim + extra, k["unit"]])
        md += "\n`gaittune robustness best.yaml` (the largest disturbance survived, by bisection):\n\n" + \
              table(rows, ["kind", "limit", "unit"]) + "\n"
    return md


def hand_section(work):
    d = os.path.join(work, "hand")
    if not os.path.isdir(d):
        return None
    cyc = load(os.path.join(d, "cycle.json.out")) or {}
    quick = load(os.path.join(d, "quick.json.out")) or {}
    it = quick.get("settled_iterates") or {}
    runs = []
    for c in ("osc-closed", "osc-open", "hip-torque"):
        for v in ("1.5", "2.5", "3.6"):
            s = load(os.path.join(d, f"{c}-{v}", "summary.json"))
            if s:
                runs.append({"controller": c, "speed": float(v), "fell": s.get("fell"),
                             "survived_s": s.get("survived_s"), "mean_speed_x": s.get("mean_speed_x"),
                             "roll_rms_deg": s.get("stance_roll_err_rms_deg"),
                             "pitch_rms_deg": s.get("stance_pitch_err_rms_deg")})
    return {"cycle_1_5": {"stable": cyc.get("stable"), "max_multiplier": cyc.get("max_multiplier_magnitude"),
                          "decay_measured": (cyc.get("decay") or {}).get("measured_rate"),
                          "decay_predicted": (cyc.get("decay") or {}).get("linear_prediction_rate")},
            "quick_1_5": {"score": quick.get("cycle_score"), "converging": it.get("converging"),
                          "strides": it.get("strides"), "rho_first": it.get("rho_first"), "rho": it.get("rho")},
            "runs": runs}


def hand_md(r):
    if r is None:
        return "## The hand-set trot\n<a id=\"hand-set\"></a>\n\nNot measured in this run.\n"
    rows = [[x["controller"], sig(x["speed"]),
             f"fell at {sig(x['survived_s'])} s" if x["fell"] else sig(x["mean_speed_x"]),
             "" if x["fell"] else f"{sig(x['roll_rms_deg'])} / {sig(x['pitch_rms_deg'])}"] for x in r["runs"]]
    c, q = r["cycle_1_5"], r.get("quick_1_5") or {}
    return ("## The hand-set trot\n<a id=\"hand-set\"></a>\n\n`problems/params/hand.yaml` (the defaults): "
            f"`gaittune cycle --params problems/params/hand.yaml --speed 1.5`: "
            f"{'a stable cycle' if c['stable'] else 'no stable cycle'}, max \\|λ\\| {sig(c['max_multiplier'])}, "
            f"decay per stride {sig(c.get('decay_measured'))} measured, {sig(c.get('decay_predicted'))} predicted. "
            f"The tuning's quick score (`--quick`): {sig(q.get('score'))}; over {sig(q.get('strides'))} strides from "
            f"the settled point the stride-to-stride distance goes from {sig(q.get('rho_first'))} (first 6) to "
            f"{sig(q.get('rho'))} (last 6, scaled), {'converging' if q.get('converging') else 'not converging'}. "
            "`gaittune simulate --params problems/params/hand.yaml --controller C --speed V --duration 30`:\n\n" +
            table(rows, ["controller", "V (m/s)", "mean v_x (m/s)", "stance roll / pitch err RMS (°)"]) + "\n")


def figures_section(work):
    f = load(os.path.join(work, "figures", "figures.json"))
    if not f:
        return None
    return {"fig10": [{k: x.get(k) for k in ("weights", "fell", "survived_s", "vy_peak_to_peak_m_s",
                                             "roll_peak_to_peak_deg", "stance_roll_err_max_deg",
                                             "stance_roll_err_rms_deg")} for x in f.get("fig10", [])],
            "fig11": {a: (f.get("fig11") or {}).get(a) for a in ("x", "y", "z")},
            "fig11_stance_steps": (f.get("fig11") or {}).get("stance_steps")}


def figures_md(r):
    if r is None:
        return "## The paper's figures\n<a id=\"paper-figures\"></a>\n\nNot measured in this run.\n"
    rows = [[x["weights"], f"fell at {sig(x['survived_s'])} s" if x["fell"] else sig(x["vy_peak_to_peak_m_s"]),
             "" if x["fell"] else sig(x["roll_peak_to_peak_deg"]), "" if x["fell"] else sig(x["stance_roll_err_max_deg"]),
             "" if x["fell"] else sig(x["stance_roll_err_rms_deg"])] for x in r["fig10"]]
    rows11 = []
    for a in ("x", "y", "z"):
        v = r["fig11"].get(a) or {}
        pk, rms = v.get("peak_n"), v.get("rms_difference_n")
        rows11.append([a, sig(pk), sig(rms), sig(100 * rms / pk if pk and rms is not None else None)])
    return ("## The paper's figures\n<a id=\"paper-figures\"></a>\n\n`gaittune figures --params "
            "problems/params/hand.yaml --speed 1.5` (20 s runs, scored after 10 s). Fig. 10, the task weights:\n\n" +
            table(rows, ["weights", "lateral v p-p (m/s)", "roll p-p (°)", "stance roll err max (°)",
                         "stance roll err RMS (°)"]) +
            f"\n\nFig. 11, the LF foot's ground reaction force over its last complete stance "
            f"({sig(r.get('fig11_stance_steps'))} control steps), osc-closed (no force sensing) against osc-open "
            "(sensed forces):\n\n" +
            table(rows11, ["axis", "peak (N)", "RMS difference (N)", "RMS difference / peak (%)"]) + "\n")


def simulation_section(work):
    out = {}
    for name in ("stand", "drop_soft", "drop_rigid", "drop_dt05"):
        s = load(os.path.join(work, "sim", name, "summary.json"))
        if s:
            out[name] = {k: s.get(k) for k in ("duration_s", "fell", "foot_drift_max_m", "grf_z_over_mg",
                                                "max_foot_penetration_m")}
    return out or None


def simulation_md(r):
    if r is None:
        return "## Simulation\n<a id=\"simulation\"></a>\n\nNot measured in this run.\n"
    what = {"stand": "standing 10 s", "drop_soft": "dropped 0.2 m, soft contact (5 s)",
            "drop_rigid": "dropped 0.2 m, rigid contact (5 s)",
            "drop_dt05": "dropped 0.2 m, soft contact, 0.5 ms steps (5 s)"}
    mm = lambda v: sig(1e3 * v) if v is not None else sig(None)
    rows = [[what[k], "fell" if v["fell"] else "stands", mm(v["foot_drift_max_m"]), sig(v["grf_z_over_mg"]),
             mm(v["max_foot_penetration_m"])] for k, v in r.items()]
    return ("## Simulation\n<a id=\"simulation\"></a>\n\nThe built-in quadruped on the stand controller, "
            "`gaittune simulate --controller stand --duration 10` (and `--drop 0.2 [--rigid | --dt 0.0005 --rate 2000] "
            "--duration 5`):\n\n" +
            table(rows, ["run", "", "largest foot drift (mm)", "mean GRF / m g", "deepest foot penetration (mm)"]) +
            "\n")


def dynamics_section(work):
    v = load(os.path.join(work, "verify.json"))
    if not v:
        return None
    return {"configs": v.get("configs"), "below_eq59": v.get("below_eq59"), "within_eq59": v.get("within_eq59"),
            "at_heuristic": v.get("at_heuristic")}


def dynamics_md(r):
    if r is None:
        return "## Dynamics\n<a id=\"dynamics\"></a>\n\nNot measured in this run.\n"
    h = r.get("at_heuristic") or {}
    rows = [["Λ̃", sig(h.get("lambda_rel_err"), 2)], ["J̃ᵀ", sig(h.get("jtildeT_rel_err"), 2)],
            ["b̃", sig(h.get("b_rel_err"), 2)]]
    return ("## Dynamics\n<a id=\"dynamics\"></a>\n\n`gaittune verify`: Table 2 against the closed form at a "
            "mid-stance trot state with the Eq. 58 ground mass (relative error):\n\n" +
            table(rows, ["quantity", "relative error"]) +
            f"\n\nOf {sig(r['configs'])} random trot stances, {sig(r.get('within_eq59'))} have their error minimum in "
            f"Eq. 59's range ({sig(r.get('below_eq59'))} below it).\n")


def robots_section(work):
    out = []
    for p in sorted(glob.glob(os.path.join(work, "robots", "*.check.json"))):
        j = load(p)
        if not j:
            continue
        n = os.path.basename(p)[: -len(".check.json")]
        out.append({"robot": n, "stands": j.get("stands"), "mass_kg": j.get("mass_kg"),
                    "drift_mm": 1e3 * j["drift_m"] if j.get("drift_m") is not None else None,
                    "least_margin_rad": j.get("min_limit_margin_rad"),
                    "largest_torque_fraction": j.get("max_torque_over_limit"),
                    "warnings": len(j.get("warnings") or [])})
    for p in sorted(glob.glob(os.path.join(work, "robots", "*.init.log"))):
        n = os.path.basename(p)[: -len(".init.log")]
        if not any(r["robot"] == n for r in out):
            with open(p) as f:
                last = [l for l in f.read().splitlines() if "error" in l]
            out.append({"robot": n, "refused": last[-1] if last else "refused"})
    return out


def robots_md(rs):
    rows = []
    for r in rs:
        if "refused" in r:
            # robot init's own reason: the expectation after "file: field: " (what it needed and did not find)
            why = r["refused"].split(": ", 3)[-1] if r["refused"].count(": ") >= 3 else r["refused"]
            rows.append([r["robot"], "", "refused by robot init: " + why.replace("|", "/"), "", "", "", ""])
        else:
            rows.append([r["robot"], sig(r["mass_kg"]), "stands" if r["stands"] else "cannot stand",
                         sig(r["drift_mm"]), sig(r["least_margin_rad"]), sig(r["largest_torque_fraction"]),
                         sig(r["warnings"])])
    return ("## Test robots\n<a id=\"robots\"></a>\n\n`gaittune robot init models/test/R.urdf` (with its SRDF where "
            "there is one), then `gaittune robot check`:\n\n" +
            table(rows, ["robot", "mass (kg)", "check", "drift (mm)", "least joint margin (rad)",
                         "largest standing torque / limit", "warnings"]) + "\n")


def pipelines_section(work):
    """The test robots through scripts/robot_pipeline.sh (results.sh's pipelines folder, one folder per robot)."""
    out = []
    for d in sorted(glob.glob(os.path.join(work, "pipelines", "*", ""))):
        r = staged_section(d)
        name = os.path.basename(os.path.dirname(d))
        if r is None:
            out.append({"robot": name, "failed": True})
            continue
        r["robot"] = name
        out.append(r)
    return out


def pipelines_md(rs, budget):
    dur, runs = replays_ran(next((r["stages"] for r in rs if r.get("stages")), []))
    rows = []
    for r in rs:
        if r.get("failed"):
            rows.append([r["robot"], "", "the pipeline wrote no tune result", "", "", "", ""])
            continue
        stages = r["stages"]
        best = next((st for st in stages if st["speed_m_s"] == r["top_stable_speed_m_s"]), None)
        at = "" if best is None else \
            f"{sig(best['replay_mean_speed_x'])} m/s, {sig(best['replay_stance_roll_err_rms_deg'])}° / " \
            f"{sig(best['replay_stance_pitch_err_rms_deg'])}°, {best['perturbed_survived']}/{best['perturbed_runs']}, " \
            f"\\|λ\\| {sig(best['max_multiplier'])}"
        above = [st for st in stages if best is None or st["speed_m_s"] > best["speed_m_s"]]
        stop = "" if not above else f"{sig(above[0]['speed_m_s'])} m/s: {stage_verdict(above[0])}"
        tuned = "0" if not stages else f"1: {sig(stages[0]['speed_m_s'])}" if len(stages) == 1 else \
            f"{len(stages)}: {sig(stages[0]['speed_m_s'])}–{sig(stages[-1]['speed_m_s'])}"
        rows.append([r["robot"], sig(r.get("mass_kg")), f"{tuned} (of the climb to {sig(r.get('ladder_top_m_s'))})",
                     f"**{sig(best['speed_m_s'])}**" if best else "**none**", at, stop,
                     sig(r["time"]["tune_wall_s"])])
    return ("## Test robots through the pipeline\n<a id=\"pipelines\"></a>\n\n"
            f"`scripts/robot_pipeline.sh models/test/R.urdf --budget {budget}` (with its SRDF where there is one): robot "
            "init, robot check, `problem init --speed max`, tune with "
            f"{budget} evaluations per stage (the template's 300 would take hours per robot), then per stage the full "
            f"cycle analysis, a {dur} s replay and {runs} perturbed ones. A stage is a stable, robust trot when it is "
            "feasible, its cycle stable, its replay and every perturbed replay standing.\n\n" +
            table(rows, ["robot", "mass (kg)", "stages tuned (m/s)", "top stable, robust (m/s)",
                         f"there: {dur} s replay v_x, stance roll / pitch RMS, perturbed, cycle",
                         "the first stage above that is not", "tune (s, time)"]) + "\n")


def steering_section(work):
    """The steering tune, the courses from perturbed starts (the study store's runs) and steady-turn cycles."""
    r = {"tune": tuned_section(work, "steer"), "courses": [], "cycles": []}
    db = os.path.join(work, "courses", "study.sqlite")
    if os.path.exists(db):
        con = sqlite3.connect(db)
        rows = con.execute("select scenario, fell, summary from runs where evaluation = "
                           "(select min(id) from evaluations) order by run").fetchall()
        con.close()
        by = {}
        for sc, fell, s in rows:
            by.setdefault(sc, []).append((fell, json.loads(s)))
        for sc, v in by.items():
            def worst(k, absolute=False):
                xs = [abs(s[k]) if absolute else s[k] for _, s in v if s.get(k) is not None]
                return max(xs) if xs else None
            r["courses"].append({"course": sc, "runs": len(v), "survived": sum(1 for f, _ in v if not f),
                                 "track_vx_rms_m_s": worst("track_vx_rms_m_s"),
                                 "track_vy_rms_m_s": worst("track_vy_rms_m_s"),
                                 "track_wz_rms_rad_s": worst("track_wz_rms_rad_s"),
                                 "heading_error_end_deg": worst("heading_error_end_deg", True),
                                 "heading_error_max_deg": worst("heading_error_max_deg"),
                                 "path_deviation_end_m": worst("path_deviation_end_m")})
    for p in sorted(glob.glob(os.path.join(work, "steer", "cycle_*.json.out"))):
        c = load(p) or {}
        r["cycles"].append({"command": re.search(r"cycle_(.*)\.json\.out", p).group(1), "stable": c.get("stable"),
                            "max_multiplier": c.get("max_multiplier_magnitude")})
    return r


def steering_md(r):
    md = "## Steering\n<a id=\"steering\"></a>\n\n"
    t = r.get("tune")
    if t:
        md += (f"`gaittune tune problems/steer-2.yaml` (the lateral and yaw laws on the 3.6 m/s trot, turns of "
               f"±0.5 rad/s and sideways trots of ±0.3 m/s at 2 m/s, the turn-90 course, straight at 3.6 m/s): "
               f"objective {sig(t['objective'])} at call {sig(t['best_evaluation'])} of {sig(t['calls'])}, "
               f"feasible {sig(t['feasible'])}; its best is `problems/params/steer.yaml`.\n\n")
    rows = [[c["course"], f"{c['survived']}/{c['runs']}", sig(c["track_vx_rms_m_s"], 3),
             sig(c["track_vy_rms_m_s"], 3), sig(c["track_wz_rms_rad_s"], 3), sig(c["heading_error_end_deg"], 3),
             sig(c["heading_error_max_deg"], 3), sig(c["path_deviation_end_m"], 3)] for c in r["courses"]]
    if rows:
        md += ("`gaittune tune problems/drive-courses.yaml`: `params/steer.yaml` on each course of problems/courses/ "
               "from ten perturbed starts; the worst run of the ten for each figure (tracking RMS of the heading-frame "
               "velocities and the yaw rate against the ramped commands, heading error at the end and its largest, "
               "distance from the commanded path at the end):\n\n" +
               table(rows, ["course", "no fall", "v_x RMS (m/s)", "v_y RMS (m/s)", "ω_z RMS (rad/s)",
                            "heading end (deg)", "heading max (deg)", "path end (m)"]) + "\n\n")
    rows = [[c["command"], sig(c["stable"]), sig(c["max_multiplier"])] for c in r["cycles"]]
    if rows:
        md += ("Steady turns and sideways trots, `gaittune cycle --params problems/params/steer.yaml --command "
               "vx,vy,wz` (whole strides):\n\n" + table(rows, ["command", "stable", "largest multiplier (per stride)"]) + "\n")
    return md


def envelope_section(work, name="envelope"):
    """The envelope's grid (each point's best, named by best.yaml's stages and read from the study store:
    feasibility, quick cycle score, falls, tracking) and the schedule on the courses (simulate --perturb-seed)."""
    d = os.path.join(work, name)
    calls, wall = tune_time(os.path.join(work, name + ".tune.log"))
    r = {"calls": calls, "time": {"tune_wall_s": wall}, "points": [], "courses": []}
    try:
        with open(os.path.join(d, "best.yaml")) as f:
            text = f.read()
    except OSError:
        text = ""
    db = os.path.join(d, "study.sqlite")
    con = sqlite3.connect(db) if text and os.path.exists(db) else None
    for k, block in enumerate(text.split("\n  - speed_m_s: ")[1:]):
        field = lambda name: re.search(r"^    " + name + r": (\S+)", block, re.M)  # noqa: E731
        objective = float(field("objective").group(1))
        row = con.execute("select id, terms from evaluations where stage = ? and objective = ? and cut = 0 "
                          "order by id limit 1", (k, objective)).fetchone() if con else None
        runs = [json.loads(x[0]) for x in con.execute("select summary from runs where evaluation = ? order by run",
                                                      (row[0],))] if row else []
        ok = [x for x in runs if not x.get("fell")]

        def mean(key):
            v = [x[key] for x in ok if x.get(key) is not None]
            return sum(v) / len(v) if v else None
        r["points"].append({"vx": float(block.split("\n", 1)[0]), "vy": float(field("lateral_m_s").group(1)),
                            "wz": float(field("yaw_rate_rad_s").group(1)),
                            "feasible": field("feasible").group(1) == "true",
                            "cycle_score": json.loads(row[1]).get("limit_cycle") if row else None,
                            "runs": len(runs), "falls": len(runs) - len(ok),
                            "track_vx_rms_m_s": mean("track_vx_rms_m_s"), "track_vy_rms_m_s": mean("track_vy_rms_m_s"),
                            "track_wz_rms_rad_s": mean("track_wz_rms_rad_s")})
    if con:
        con.close()
    by = {}
    for p in glob.glob(os.path.join(d, "course_*_seed*", "summary.json")):
        m = re.search(r"course_(.*)_seed(\d+)", p)
        s = load(p)
        if s is not None:
            by.setdefault(m.group(1), []).append(s)
    for n in sorted(by):
        v = by[n]

        def worst(k, absolute=False):
            xs = [abs(s[k]) if absolute else s[k] for s in v if s.get(k) is not None]
            return max(xs) if xs else None
        r["courses"].append({"course": n, "runs": len(v), "survived": sum(1 for s in v if not s.get("fell")),
                             "track_vx_rms_m_s": worst("track_vx_rms_m_s"),
                             "track_vy_rms_m_s": worst("track_vy_rms_m_s"),
                             "track_wz_rms_rad_s": worst("track_wz_rms_rad_s"),
                             "heading_error_end_deg": worst("heading_error_end_deg", True),
                             "path_deviation_end_m": worst("path_deviation_end_m")})
    return r


def envelope_md(r, title="The command envelope", anchor="envelope", command="gaittune tune problems/envelope.yaml"):
    md = f"## {title}\n<a id=\"{anchor}\"></a>\n\n"
    pts = r.get("points") or []
    if not pts:
        return md + "Not measured.\n"
    good = sum(1 for p in pts if p["feasible"])
    md += (f"`{command}`: {len(pts)} grid points, {good} feasible (no run fell and the "
           "point's own cycle score, the quick `cycle --command vx,vy,wz`, below 1). Each point's best: its cycle "
           "score (10: the trot fell or its strides do not settle), the runs that fell, and the mean tracking RMS of "
           "the runs that did not (heading-frame velocities and yaw rate against the ramped commands). Tune: "
           f"{sig(r['calls'])} evaluations in {sig(r['time']['tune_wall_s'])} s wall (time).\n\n")
    def rms(p, k):
        return "— (all fell)" if p["runs"] and p["falls"] == p["runs"] else sig(p[k], 2)
    rows = [[sig(p["vx"], 3), sig(p["vy"], 3), sig(p["wz"], 3), "yes" if p["feasible"] else "**no**",
             sig(p["cycle_score"], 3), f"{p['falls']}/{p['runs']}", rms(p, "track_vx_rms_m_s"),
             rms(p, "track_vy_rms_m_s"), rms(p, "track_wz_rms_rad_s")] for p in pts]
    md += table(rows, ["v_x (m/s)", "v_y (m/s)", "ω_z (rad/s)", "feasible", "cycle score", "fell",
                       "v_x RMS", "v_y RMS", "ω_z RMS"]) + "\n\n"
    rows = [[c["course"], f"{c['survived']}/{c['runs']}", sig(c["track_vx_rms_m_s"], 3),
             sig(c["track_vy_rms_m_s"], 3), sig(c["track_wz_rms_rad_s"], 3), sig(c["heading_error_end_deg"], 3),
             sig(c["path_deviation_end_m"], 3)] for c in r.get("courses") or []]
    if rows:
        md += ("The schedule (interpolated over the grid) on each course of problems/courses/, `gaittune simulate "
               "--params best.yaml --commands COURSE --perturb-seed K` for K = 1…10; the worst run of the ten for "
               "each figure:\n\n" +
               table(rows, ["course", "no fall", "v_x RMS (m/s)", "v_y RMS (m/s)", "ω_z RMS (rad/s)",
                            "heading end (deg)", "path end (m)"]) + "\n")
    return md


def timings_section(work):
    b = load(os.path.join(work, "bench.json")) or {}
    trot = load(os.path.join(work, "rtf_trot", "summary.json")) or {}
    stand = load(os.path.join(work, "rtf_stand", "summary.json")) or {}
    return {"bench": b, "real_time_trotting": trot.get("real_time_factor"),
            "real_time_standing": stand.get("real_time_factor")}


def timings_md(r):
    b = r.get("bench") or {}
    rows = [["trotting, hand.yaml at 1.5 m/s: simulated s per wall s", sig(r.get("real_time_trotting"))],
            ["standing: simulated s per wall s", sig(r.get("real_time_standing"))]]
    for k, what in (("recursive_closed", "Table 2 (closed chain), ns"), ("recursive_open", "Table 1 (open chain), ns"),
                    ("closed_form_closed", "closed form (closed chain), ns"), ("aba", "ABA, ns"),
                    ("ratio_closed_form_over_recursive_closed", "closed form / Table 2"),
                    ("ratio_recursive_closed_over_aba", "Table 2 / ABA")):
        if k in b:
            rows.append([what, sig(b[k] if not isinstance(b[k], dict) else b[k].get("median_ns"))])
    return ("## Timings\n<a id=\"timings\"></a>\n\nOn the machine that ran this (timings differ from run to run; "
            "report ratios measured in one run). Real-time factor of `gaittune simulate --duration 10`:\n\n" +
            table(rows, ["measured (time)", "value"]) +
            "\n\nTimings from `gaittune bench --json` (medians) and `gaittune simulate --duration 10`.\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--work")
    ap.add_argument("--out")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--pipeline", help="print the per-stage table of a scripts/robot_pipeline.sh folder")
    ap.add_argument("--sections", help="replace only these sections (results.sh --only) in --out's existing files")
    ap.add_argument("--pipeline-budget", type=int, default=100,
                    help="evaluations per stage the test robots' pipelines ran (results.sh passes its own)")
    a = ap.parse_args()
    if a.pipeline:
        r = staged_section(a.pipeline)
        print(staged_md(f"{os.path.basename(os.path.abspath(a.pipeline))} through the pipeline", "pipeline", r,
                        "scripts/robot_pipeline.sh"))
        return
    if not a.work or not a.out:
        ap.error("--work and --out (or --pipeline)")
    res = {
        "main": tuned_section(a.work, "main"),
        "trot36": tuned_section(a.work, "trot36"),
        "hip": tuned_section(a.work, "hip"),
        "second": staged_section(os.path.join(a.work, "second")),
        "hand": hand_section(a.work),
        "steering": steering_section(a.work),
        "envelope": envelope_section(a.work),
        "envelope_second": envelope_section(a.work, "envelope_second"),
        "figures": figures_section(a.work),
        "simulation": simulation_section(a.work),
        "dynamics": dynamics_section(a.work),
        "robots": robots_section(a.work),
        "pipelines": pipelines_section(a.work),
        "timings": timings_section(a.work),
    }
    md = ["# Results", "",
          "Every figure the documentation quotes, measured by `bash scripts/results.sh` (which writes this file and "
          "results.json; about three hours on 2 cores) on the code of this commit, but for sections that name the commit "
          "they were measured at (`--only` re-measures some). The other documents point here by "
          "section name. Rows and sections named \"time\" depend on the machine; everything else is the same on "
          "every run.", ""]
    if a.quick:
        md += ["**Shortened run (`--quick`): budgets of a few evaluations; these are not the figures.**", ""]
    md.append(tuned_md("Main job: the 2 m/s trot", "main-job", res["main"], "gaittune tune problems/trot-2.yaml"))
    md.append(tuned_md("The paper's 3.6 m/s trot", "trot-3-6", res["trot36"], "gaittune tune problems/trot-3.6.yaml"))
    md.append(tuned_md("The hip-torque baseline at 3.6 m/s", "hip-torque", res["hip"],
                       "gaittune tune problems/trot-3.6-hip.yaml"))
    md.append(staged_md("The second quadruped, from the template's top-speed mode", "second-robot", res["second"],
                        "scripts/robot_pipeline.sh models/quadruped_b.yaml: problem init --speed max, tune"))
    md.append(hand_md(res["hand"]))
    md.append(steering_md(res["steering"]))
    md.append(envelope_md(res["envelope"]))
    md.append(envelope_md(res["envelope_second"], "The second quadruped's command envelope", "envelope-second",
                          "gaittune problem init --robot models/quadruped_b.yaml --envelope; gaittune tune"))
    md.append(figures_md(res["figures"]))
    md.append(simulation_md(res["simulation"]))
    md.append(dynamics_md(res["dynamics"]))
    md.append(robots_md(res["robots"]))
    md.append(pipelines_md(res["pipelines"], a.pipeline_budget))
    md.append(timings_md(res["timings"]))
    os.makedirs(a.out, exist_ok=True)
    if a.sections:
        md, res = merged(a.out, a.sections.split(","), md, res)
    with open(os.path.join(a.out, "results.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(a.out, "results.json"), "w") as f:
        json.dump(res, f, indent=1, sort_keys=True)
        f.write("\n")


def anchor_of(block):
    m = re.search(r'<a id="([^"]+)"></a>', block)
    return m.group(1) if m else None


def merged(out, keys, md, res):
    """The results.md and results.json in `out` with only the sections of `keys` replaced by this run's (the order
    of the new file; a section the old file lacks goes where the new file has it)."""
    unknown = [k for k in keys if k not in res]
    if unknown:
        sys.exit(f"results_report: --sections: unknown {', '.join(unknown)} (known: {', '.join(res)})")
    try:
        with open(os.path.join(out, "results.md")) as f:
            old_md = f.read()
        old_res = load(os.path.join(out, "results.json")) or {}
    except OSError:
        return md, res
    # The old file's sections by anchor; md's section blocks follow its header lines in the order of res.
    old_blocks = {anchor_of(b): "## " + b for b in old_md.split("\n## ")[1:]}
    header, blocks = [old_md.split("\n## ")[0]], md[-len(res):]
    keep = []
    for key, block in zip(res, blocks):
        a = anchor_of(block)
        keep.append(block if key in keys or a not in old_blocks else old_blocks[a])
    new_res = dict(old_res)
    new_res.update({k: res[k] for k in keys})
    return header + keep, new_res


if __name__ == "__main__":
    main()
