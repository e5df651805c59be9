"""The convergence matrix's cost before it runs: every run's time steps from its numerics
(stf.units.run_numerics through stf.run.forcefield.numerics_for) times its particle number,
summed per state and converted to CPU hours at given atom-steps per second per core.

``python -m stf.convergence_cost --configfile profiles/convergence/convergence.yaml`` prints the
table (config.yaml with the overlay merged over it, as snakemake --configfile merges). A
stress-controlled run is counted at the rate of the state's first rate-controlled run (its
steps per strain do not depend on the rate here: mass and stiffness both scale with it) and may
take up to periodic.stress_control.max_step_factor times that.
"""

from __future__ import annotations

import argparse
import copy
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import pandas as pd
import yaml
from snakemake.utils import update_config

from stf.config import check_config
from stf.geometry import periodic_plan
from stf.geometry.periodic import run_spec
from stf.run.forcefield import numerics_for

#: the schema, relative to the checkout (``--repo``)
SCHEMA = Path("workflow") / "schemas" / "config.schema.yaml"
#: atom-steps per second per core of the periodic cell: loaded and quiet cores
#: (docs/performance.md: 0.6e6 measured at load 5-7, 1.3e6 on a nearly idle machine)
ATOM_STEPS_PER_S = (0.6e6, 1.3e6)


def run_costs(config: Mapping[str, Any]) -> pd.DataFrame:
    """One row per (state, rate or stress) of the convergence states of the resolved
    ``config``: runs (phi x seeds), particles, strain, steps per run and atom-steps in all."""
    per = config["periodic"]
    runs_per_point = len(per["solid_fractions"]) * len(per["seeds"])
    rows = []
    for state in periodic_plan.convergence_states(config):
        n = periodic_plan.state_value(config, state, "n_particles")
        rates = periodic_plan.state_list(config, state, "shear_rates_1_per_s")
        stresses = periodic_plan.state_list(config, state, "shear_stresses_pa")
        points = [("rate", r, r) for r in rates] + [
            ("stress", s, rates[0] if rates else s) for s in stresses
        ]
        for control, point, rate in points:
            spec = run_spec(config, state, rate)
            steps = numerics_for(spec).steps(spec["run"]["strain"])
            rows.append(
                {
                    "state": state,
                    "control": control,
                    "point": point,
                    "runs": runs_per_point,
                    "n_particles": n,
                    "strain": spec["run"]["strain"],
                    "steps_per_run": steps,
                    "atom_steps": float(runs_per_point * n * steps),
                }
            )
    return pd.DataFrame(rows)


def cpu_hours(atom_steps: float, rate: float) -> float:
    """CPU hours of ``atom_steps`` at ``rate`` atom-steps per second per core."""
    return atom_steps / rate / 3600.0


def load_config(overlays: Sequence[Path], repo: Path = Path(".")) -> dict[str, Any]:
    """The checkout ``repo``'s config.yaml with ``overlays`` merged over it, validated and
    resolved."""
    config = yaml.safe_load((repo / "config.yaml").read_text()) or {}
    for path in overlays:
        update_config(config, copy.deepcopy(yaml.safe_load(Path(path).read_text()) or {}))
    return check_config(config, repo / SCHEMA)


def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--configfile", type=Path, action="append", default=[], required=True)
    ap.add_argument("--repo", type=Path, default=Path("."), help="the checkout (default: .)")
    args = ap.parse_args(argv)
    costs = run_costs(load_config(args.configfile, args.repo))
    total = costs["atom_steps"].sum()
    per_state = costs.groupby("state", sort=False)["atom_steps"].sum()
    slow, fast = ATOM_STEPS_PER_S
    print("| state | runs | atom-steps | CPU-h (quiet - loaded) | share |")
    print("|---|---:|---:|---:|---:|")
    for state, steps in per_state.items():
        runs = int(costs.loc[costs["state"] == state, "runs"].sum())
        hours = f"{cpu_hours(steps, fast):.2f} - {cpu_hours(steps, slow):.2f}"
        print(f"| {state} | {runs} | {steps:.3g} | {hours} | {100 * steps / total:.0f} % |")
    hours = f"{cpu_hours(total, fast):.1f} - {cpu_hours(total, slow):.1f}"
    print(f"| all | {int(costs['runs'].sum())} | {total:.3g} | {hours} | 100 % |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
