# Rules of the couette stage (opt-in: couette.enabled): the planar Couette cell between rough
# amorphous walls cut from a periodic packing (stf.geometry.couette, docs/couette-cell.md). One
# cell per (solid fraction, seed, gap), one rate-controlled LAMMPS job per cell and shear rate
# (stf.geometry.couette_plan), every run's row in results/micro/couette/runs.csv and the seed
# averages per (gap, rate) in results/micro/couette/gap_series.csv, the wall correction fitted
# over the gaps (results/micro/couette/wall_correction.csv), and the profile figure.
from stf.geometry import couette_plan

CW = config["couette"]
CW_CELL = couette_plan.CELL
CW_RUN = couette_plan.RUN
CW_RUNS = couette_plan.runs(config)


rule couette_cell:
    input:
        packing=lambda w: periodic_plan.packing_file(
            config, w.phi, w.seed, rules.make_packing.output.data
        ),
        code=import_closure("workflow/scripts/couette_cell.py"),
    output:
        data=f"{CW_CELL}/cell.data",
        summary=f"{CW_CELL}/cell.json",
    log:
        "logs/couette/cell_phi{phi}_seed{seed}_H{gap}.log",
    wildcard_constraints:
        phi=r"[0-9.]+",
        seed=r"\d+",
        gap=r"[0-9.e+-]+",
    threads: 1
    params:
        spec=lambda w: couette_plan.cell_spec(config, float(w.gap)),
    script:
        "../scripts/couette_cell.py"


rule couette_shear:
    input:
        data=rules.couette_cell.output.data,
        cell=rules.couette_cell.output.summary,
        plugin=PLUGIN_SO,
        template=LMP_INPUTS / "couette.in",
        forcefield=LMP_INPUTS / "forcefield.in",
        code=import_closure("workflow/scripts/couette_shear.py"),
    output:
        summary=f"{CW_RUN}/summary.json",
        series=f"{CW_RUN}/series.csv",
        profiles=f"{CW_RUN}/profiles.csv",
        particles=f"{CW_RUN}/particles.dump",
        final_particles=f"{CW_RUN}/final_particles.dump",
    log:
        "logs/couette/phi{phi}_seed{seed}_H{gap}_gd{rate}.log",
    benchmark:
        "benchmarks/couette/phi{phi}_seed{seed}_H{gap}_gd{rate}.tsv"
    wildcard_constraints:
        phi=r"[0-9.]+",
        seed=r"\d+",
        gap=r"[0-9.e+-]+",
        rate=r"[0-9.e+-]+",
    threads: CW["mpi_tasks"]
    resources:
        tasks=CW["mpi_tasks"],
    params:
        spec=lambda w: couette_plan.run_spec(
            config, float(w.gap), float(w.rate), int(w.seed)
        ),
    script:
        "../scripts/couette_shear.py"


rule couette_table:
    input:
        code=import_closure("workflow/scripts/couette_table.py"),
        summaries=[f"{run}/summary.json" for run in CW_RUNS],
    output:
        table="results/micro/couette/gap_series.csv",
        runs="results/micro/couette/runs.csv",
    log:
        "logs/couette/couette_table.log",
    script:
        "../scripts/couette_table.py"


rule couette_wall_correction:
    # eta_app = eta_bulk / (1 + 2 b / H) fitted per rate over the stationary gaps, against the
    # periodic bulk of the same state, phi and rate (stf.couette_correction)
    input:
        code=import_closure("workflow/scripts/couette_wall_correction.py"),
        gap_series=rules.couette_table.output.table,
        periodic=rules.periodic_table.output.table,
    output:
        table="results/micro/couette/wall_correction.csv",
    log:
        "logs/couette/couette_wall_correction.log",
    script:
        "../scripts/couette_wall_correction.py"


rule figure_couette_profiles:
    # the first seed's runs: one curve per gap and rate
    input:
        code=import_closure("workflow/scripts/figure_couette_profiles.py"),
        profiles=[
            f"{run}/profiles.csv" for run in couette_plan.runs(config, first_seed=True)
        ],
        summaries=[
            f"{run}/summary.json" for run in couette_plan.runs(config, first_seed=True)
        ],
    output:
        **figure_outputs("couette_profiles", "Micro-rheology"),
    log:
        "logs/figures/couette_profiles.log",
    threads: 1
    resources:
        tasks=1,
    params:
        dpi=config["figures"]["dpi"],
    script:
        "../scripts/figure_couette_profiles.py"


if CW["enabled"]:
    FINAL_TARGETS.extend(rules.couette_table.output)
    FINAL_TARGETS.extend(rules.couette_wall_correction.output)
    FINAL_TARGETS.extend(
        [f"results/figures/couette_profiles.{ext}" for ext in ("png", "svg")]
    )
