# Rules of the oscillatory stage (opt-in: oscillatory.enabled): the periodic cell under the
# imposed strain gamma0 sin(2 pi f t), one LAMMPS job per (state, solid fraction, seed,
# frequency, strain amplitude) (stf.geometry.periodic_plan.oscillatory_runs), and the
# seed-averaged table results/micro/periodic/oscillatory.csv (docs/oscillatory.md).
from stf.geometry.periodic import oscillatory_run_spec

PER_OSC_RUN = periodic_plan.OSCILLATORY_RUN


rule periodic_oscillatory:
    input:
        packing=lambda w: periodic_plan.packing_file(
            config,
            w.phi,
            w.seed,
            rules.make_packing.output.data,
            n_particles=periodic_plan.oscillatory_particles(config, w.state),
        ),
        plugin=PLUGIN_SO,
        template=LMP_INPUTS / "periodic_shear.in",
        forcefield=LMP_INPUTS / "forcefield.in",
        control=LMP_INPUTS / "oscillatory_control.in",
        code=import_closure("workflow/scripts/periodic_oscillatory.py"),
    output:
        summary=f"{PER_OSC_RUN}/summary.json",
        series=f"{PER_OSC_RUN}/series.csv",
        particles=f"{PER_OSC_RUN}/particles.dump",
        final_particles=f"{PER_OSC_RUN}/final_particles.dump",
        final_pairs=f"{PER_OSC_RUN}/final_pairs.dump",
    log:
        "logs/periodic/oscillatory_{state}_phi{phi}_seed{seed}_f{frequency}_g{amplitude}.log",
    benchmark:
        "benchmarks/periodic/oscillatory_{state}_phi{phi}_seed{seed}_f{frequency}_g{amplitude}.tsv"
    wildcard_constraints:
        state=r"[A-Za-z][A-Za-z0-9_-]*",
        phi=r"[0-9.]+",
        seed=r"\d+",
        frequency=r"[0-9.e+-]+",
        amplitude=r"[0-9.e+-]+",
    threads: periodic_tasks
    resources:
        tasks=periodic_tasks,
    params:
        spec=lambda w: oscillatory_run_spec(
            config,
            w.state,
            float(w.frequency),
            float(w.amplitude),
            phi=float(w.phi),
            seed=int(w.seed),
        ),
    script:
        "../scripts/periodic_oscillatory.py"


rule oscillatory_table:
    input:
        code=import_closure("workflow/scripts/oscillatory_table.py"),
        summaries=[
            f"{run}/summary.json" for run in periodic_plan.oscillatory_runs(config)
        ],
    output:
        table="results/micro/periodic/oscillatory.csv",
    log:
        "logs/periodic/oscillatory_table.log",
    script:
        "../scripts/oscillatory_table.py"


rule oscillatory_cox_merz:
    # |eta*| and eta' against the steady viscosity at the peak rate (stf.run.cox_merz).
    input:
        code=import_closure("workflow/scripts/oscillatory_cox_merz.py"),
        oscillatory=rules.oscillatory_table.output.table,
        rate_table=rules.periodic_table.output.table,
        stress_table=rules.periodic_table.output.stress_table,
    output:
        "results/micro/periodic/oscillatory_cox_merz.csv",
    log:
        "logs/periodic/oscillatory_cox_merz.log",
    script:
        "../scripts/oscillatory_cox_merz.py"


if config["oscillatory"]["enabled"]:
    FINAL_TARGETS.extend(rules.oscillatory_table.output)
    FINAL_TARGETS.extend(rules.oscillatory_cox_merz.output)
