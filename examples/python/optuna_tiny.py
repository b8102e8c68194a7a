#!/usr/bin/env python3
"""Optuna drives gaittune: a TPE search over problems/tiny.yaml's own parameters and bounds, every trial one
gaittune.Problem.evaluate (the evaluation `gaittune tune` stores), the study in Optuna's SQLite store.

  PYTHONPATH=build/python python3 examples/python/optuna_tiny.py [--trials 10] [--out DIR] [--storage sqlite:///PATH]

The default storage is DIR/optuna.sqlite (DIR: --out, default optuna_tiny): beside a gaittune study.sqlite, a
store of the same evaluations by another optimiser. Rerun with the same storage to add trials to the study."""
import argparse
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]  # the repository: examples/python/ is two levels down
try:
    import gaittune
except ImportError:  # not on PYTHONPATH: the default build folder's module
    sys.path.insert(0, str(ROOT / "build" / "python"))
    import gaittune

import optuna


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=10, help="trials (evaluations) to add to the study")
    ap.add_argument("--out", default="optuna_tiny", help="output folder (the default storage's)")
    ap.add_argument("--storage", default=None, help="an Optuna storage URL (default sqlite:///OUT/optuna.sqlite)")
    ap.add_argument("--seed", type=int, default=0, help="the TPE sampler's seed")
    args = ap.parse_args()

    problem = gaittune.Problem.load(str(ROOT / "problems" / "tiny.yaml"))
    lower, upper = problem.bounds  # the problem's own bounds, in param_names order
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    storage = args.storage or f"sqlite:///{(out / 'optuna.sqlite').resolve()}"

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    study = optuna.create_study(study_name=problem.name, storage=storage, load_if_exists=True,
                                direction="minimize", sampler=optuna.samplers.TPESampler(seed=args.seed))
    if len(study.trials) == 0:  # a new study starts at the problem's initial point, as gaittune tune does
        study.enqueue_trial(dict(zip(problem.param_names, map(float, problem.initial))))

    def objective(trial):
        x = {name: trial.suggest_float(name, float(lo), float(hi))
             for name, lo, hi in zip(problem.param_names, lower, upper)}
        result = problem.evaluate(x)  # both runs of the scenario (perturbation seeds 0 and 1)
        trial.set_user_attr("feasible", bool(result["feasible"]))
        trial.set_user_attr("score", float(result["score"]))
        trial.set_user_attr("terms", {k: float(v) for k, v in result["terms"].items()})
        return float(result["objective"])

    study.optimize(objective, n_trials=args.trials)

    best = study.best_trial
    if not math.isfinite(best.value):
        sys.exit(f"optuna_tiny: no finite objective in {len(study.trials)} trials")
    print(f"study {study.study_name!r} in {storage}: {len(study.trials)} trials")
    print(f"best objective {best.value!r} (trial {best.number}, feasible {best.user_attrs.get('feasible')})")
    for name, value in best.params.items():
        print(f"  {name} = {value!r}")


if __name__ == "__main__":
    main()
