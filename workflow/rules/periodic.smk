# Rules of the periodic stage: Lees-Edwards shear of the periodic cell (the bulk reference).
# One LAMMPS job per (state, solid fraction, seed, shear rate) under rate control and per
# (state, solid fraction, seed, shear stress) under stress control (stf.geometry.periodic_plan). The
# seed-averaged tables results/micro/periodic/viscosity.csv (rate control) and
# flow_curve_stress.csv (stress control) are what the fit, cone-plate, YADE and figures
# stages read; viscosity_runs.csv holds every run's own row.
from stf.geometry import periodic_plan
from stf.geometry.periodic import run_spec, stress_run_spec

PER = config["periodic"]
PER_RUN = periodic_plan.RATE_RUN
PER_STRESS_RUN = periodic_plan.STRESS_RUN
PER_CONTROL_INPUTS = [
    LMP_INPUTS / "stress_control.in",
    LMP_INPUTS / "stress_control_final.in",
]


rule periodic_packing:
    # Packings for the phi sweep / extra seeds (same template and script as make_packing).
    input:
        code=import_closure("workflow/scripts/packing_make.py"),
        template=LMP_INPUTS / "packing.in",
    output:
        data="results/micro/periodic/packings/phi{phi}_seed{seed}.data",
        summary="results/micro/periodic/packings/phi{phi}_seed{seed}.json",
    log:
        "logs/periodic/packing_phi{phi}_seed{seed}.log",
    benchmark:
        "benchmarks/periodic/packing_phi{phi}_seed{seed}.tsv"
    wildcard_constraints:
        phi=r"[0-9.]+",
        seed=r"\d+",
    threads: config["packing"]["mpi_tasks"]
    resources:
        tasks=config["packing"]["mpi_tasks"],
    params:
        n_particles=config["packing"]["n_particles"],
        max_overlap=config["packing"]["max_overlap"],
        radius_ratio=config["suspension"]["radius_ratio"],
        volume_ratio=config["suspension"]["volume_ratio"],
        solid_fraction=lambda wildcards: float(wildcards.phi),
        seed=lambda wildcards: int(wildcards.seed),
    script:
        "../scripts/packing_make.py"


use rule periodic_packing as periodic_packing_sized with:
    # Packings of a state with its own n_particles: the same job at that number.
    output:
        data=f"{periodic_plan.PACKINGS}/n{{n}}/phi{{phi}}_seed{{seed}}.data",
        summary=f"{periodic_plan.PACKINGS}/n{{n}}/phi{{phi}}_seed{{seed}}.json",
    log:
        "logs/periodic/packing_n{n}_phi{phi}_seed{seed}.log",
    benchmark:
        "benchmarks/periodic/packing_n{n}_phi{phi}_seed{seed}.tsv"
    wildcard_constraints:
        n=r"\d+",
    params:
        n_particles=lambda wildcards: int(wildcards.n),


rule periodic_shear:
    input:
        packing=lambda w: periodic_plan.packing_file(
            config, w.phi, w.seed, rules.make_packing.output.data, w.state
        ),
        plugin=PLUGIN_SO,
        template=LMP_INPUTS / "periodic_shear.in",
        forcefield=LMP_INPUTS / "forcefield.in",
        controls=PER_CONTROL_INPUTS,
        code=import_closure("workflow/scripts/periodic_shear.py"),
    output:
        summary=f"{PER_RUN}/summary.json",
        series=f"{PER_RUN}/series.csv",
        particles=f"{PER_RUN}/particles.dump",
        final_particles=f"{PER_RUN}/final_particles.dump",
        final_pairs=f"{PER_RUN}/final_pairs.dump",
    log:
        "logs/periodic/{state}_phi{phi}_seed{seed}_gd{rate}.log",
    benchmark:
        "benchmarks/periodic/{state}_phi{phi}_seed{seed}_gd{rate}.tsv"
    wildcard_constraints:
        state=r"[A-Za-z][A-Za-z0-9_-]*",
        phi=r"[0-9.]+",
        seed=r"\d+",
        rate=r"[0-9.e+-]+",
    threads: periodic_tasks
    resources:
        tasks=periodic_tasks,
    params:
        spec=lambda w: run_spec(
            config, w.state, float(w.rate), phi=float(w.phi), seed=int(w.seed)
        ),
    script:
        "../scripts/periodic_shear.py"


rule periodic_shear_stress:
    # The initial rate (numerics) comes from the rate-controlled runs of the same state,
    # phi and seed (stf.geometry.periodic.with_estimated_rate), and with
    # stress_control.initial_rate_from = lower_stress from its run at the next lower stress too.
    input:
        packing=lambda w: periodic_plan.packing_file(
            config, w.phi, w.seed, rules.make_packing.output.data, w.state
        ),
        rate_runs=lambda w: [
            f"{run}/summary.json"
            for run in periodic_plan.initial_rate_runs(
                config, w.state, w.phi, w.seed, w.stress
            )
        ],
        plugin=PLUGIN_SO,
        template=LMP_INPUTS / "periodic_shear.in",
        forcefield=LMP_INPUTS / "forcefield.in",
        controls=PER_CONTROL_INPUTS,
        code=import_closure("workflow/scripts/periodic_shear.py"),
    output:
        summary=f"{PER_STRESS_RUN}/summary.json",
        series=f"{PER_STRESS_RUN}/series.csv",
        particles=f"{PER_STRESS_RUN}/particles.dump",
        final_particles=f"{PER_STRESS_RUN}/final_particles.dump",
        final_pairs=f"{PER_STRESS_RUN}/final_pairs.dump",
    log:
        "logs/periodic/{state}_phi{phi}_seed{seed}_tau{stress}.log",
    benchmark:
        "benchmarks/periodic/{state}_phi{phi}_seed{seed}_tau{stress}.tsv"
    wildcard_constraints:
        state=r"[A-Za-z][A-Za-z0-9_-]*",
        phi=r"[0-9.]+",
        seed=r"\d+",
        stress=r"[0-9.e+-]+",
    threads: periodic_tasks
    resources:
        tasks=periodic_tasks,
    params:
        spec=lambda w: stress_run_spec(
            config, w.state, float(w.stress), phi=float(w.phi), seed=int(w.seed)
        ),
    script:
        "../scripts/periodic_shear.py"


rule periodic_table:
    input:
        code=import_closure("workflow/scripts/periodic_table.py"),
        summaries=[f"{run}/summary.json" for run in periodic_plan.rate_runs(config)],
        stress_summaries=[
            f"{run}/summary.json" for run in periodic_plan.stress_runs(config)
        ],
    output:
        table="results/micro/periodic/viscosity.csv",
        stress_table="results/micro/periodic/flow_curve_stress.csv",
        runs="results/micro/periodic/viscosity_runs.csv",
    log:
        "logs/periodic/periodic_table.log",
    script:
        "../scripts/periodic_table.py"


FINAL_TARGETS.extend(rules.periodic_table.output)


rule periodic_controller_stability:
    # Whether the stress loop can hold the flow curve between neighbouring rates: the slope s of
    # the rate-controlled curve against the network's relaxation strain (stf.run.controller_stability).
    input:
        code=import_closure("workflow/scripts/controller_stability.py"),
        table=rules.periodic_table.output.table,
        summaries=[f"{run}/summary.json" for run in periodic_plan.rate_runs(config)],
        series=[f"{run}/series.csv" for run in periodic_plan.rate_runs(config)],
    output:
        "results/micro/periodic/controller_stability.csv",
    log:
        "logs/periodic/controller_stability.log",
    params:
        controller_strain=PER["stress_control"]["relaxation_strain"],
    script:
        "../scripts/controller_stability.py"


rule periodic_onset_stress:
    # The midpoint onset of each state's stress-controlled curve (stf.onset_stress).
    input:
        code=import_closure("workflow/scripts/onset_stress.py"),
        table=rules.periodic_table.output.stress_table,
    output:
        "results/micro/periodic/onset_stress.csv",
    log:
        "logs/periodic/onset_stress.log",
    script:
        "../scripts/onset_stress.py"


_PER_STRESS_COUNTS = [
    len(periodic_plan.state_list(config, state, "shear_stresses_pa"))
    for state in PER["states"]
]
if max(_PER_STRESS_COUNTS, default=0) > 0:
    FINAL_TARGETS.extend(rules.periodic_controller_stability.output)
if min((n for n in _PER_STRESS_COUNTS if n > 0), default=0) >= 3:
    FINAL_TARGETS.extend(rules.periodic_onset_stress.output)
