"""Coverage of the steady-window standard error and false-alarm rate and power of the
two-halves stationarity test, on stationary AR(1) series of known variance of the mean.

Not collected by pytest (tests/test_analysis_coverage.py asserts a few cells of it in a few
seconds). From the repository root:

    .venv/bin/python tests/benchmarks/statistics_coverage.py             # ~2 min
    .venv/bin/python tests/benchmarks/statistics_coverage.py --trials 400

Prints one markdown row per (n, n_eff): the 95 % interval's coverage (2000 trials: +-1 %
sampling error) of the previous estimate (blocking at its plateau, +-1.96 SE) and of
stf.analysis.mean_interval, the median stated/true standard error, the two-halves test's
false-alarm rate and its power against a step of one and of two standard deviations of the
process between the halves.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tests/ar1_helpers.py
from ar1_helpers import alarm_rate, coverage, plateau_coverage  # noqa: E402

#: (samples, independent samples n / tau_int) of the table
CELLS = [
    (300, 200),
    (300, 100),
    (300, 40),
    (300, 20),
    (300, 10),
    (300, 8),
    (150, 40),
    (150, 10),
    (150, 8),
    (1000, 40),
    (1000, 10),
    (1000, 8),
]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--trials", type=int, default=2000, help="series per cell (default 2000)")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = np.random.default_rng(args.seed)
    header = ["n", "n_eff", "before: +-1.96 SE", "after: t interval", "SE/true", "false alarms"]
    print("| " + " | ".join(header + ["power 1 sd", "2 sd"]) + " |")
    print("|---|---|---|---|---|---|---|---|")
    for n, n_eff in CELLS:
        before = plateau_coverage(args.trials, n, n_eff, rng)
        after, ratio = coverage(args.trials, n, n_eff, rng)
        alarms = alarm_rate(args.trials, n, n_eff, rng)
        power = [alarm_rate(args.trials, n, n_eff, rng, step=s) for s in (1.0, 2.0)]
        print(
            f"| {n} | {n_eff} | {100 * before:.1f} % | {100 * after:.1f} % | {ratio:.2f} "
            f"| {100 * alarms:.1f} % | {100 * power[0]:.0f} % | {100 * power[1]:.0f} % |",
            flush=True,
        )


if __name__ == "__main__":
    main()
