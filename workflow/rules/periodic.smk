# Rules of the periodic stage: Lees-Edwards shear of the periodic cell (the bulk reference).
# One LAMMPS job per (state, solid fraction, seed, shear rate); the combined table
# results/micro/periodic/viscosity.csv is what the fit, cone-plate, YADE and figures stages read.
from stf.periodic import rate_label, run_spec

PER = config["periodic"]
PER_STATES = list(PER["states"])
PER_RATES = [rate_label(r) for r in PER["shear_rates_1_per_s"]]
PER_PHIS = [
    f"{p:.4f}"
    for p in (PER["solid_fractions"] or [config["suspension"]["solid_fraction"]])
]
PER_SEEDS = [str(s) for s in (PER["seeds"] or [config["packing"]["seed"]])]
PER_RUN = "results/micro/periodic/runs/{state}/phi{phi}_seed{seed}/gd{rate}"


def periodic_packing(wildcards):
    """The lead's packing for the default (phi, seed); otherwise this stage's own."""
    same_phi = abs(float(wildcards.phi) - config["suspension"]["solid_fraction"]) < 5e-5
    if same_phi and int(wildcards.seed) == config["packing"]["seed"]:
        return rules.make_packing.output.data
    return (
        f"results/micro/periodic/packings/phi{wildcards.phi}_seed{wildcards.seed}.data"
    )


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


rule periodic_shear:
    input:
        packing=periodic_packing,
        plugin=PLUGIN_SO,
        template=LMP_INPUTS / "periodic_shear.in",
        forcefield=LMP_INPUTS / "forcefield.in",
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
    threads: PER["mpi_tasks"]
    resources:
        tasks=PER["mpi_tasks"],
    params:
        spec=lambda w: run_spec(
            config, w.state, float(w.rate), phi=float(w.phi), seed=int(w.seed)
        ),
    script:
        "../scripts/periodic_shear.py"


rule periodic_table:
    input:
        code=import_closure("workflow/scripts/periodic_table.py"),
        summaries=expand(
            f"{PER_RUN}/summary.json",
            state=PER_STATES,
            phi=PER_PHIS,
            seed=PER_SEEDS,
            rate=PER_RATES,
        ),
    output:
        table="results/micro/periodic/viscosity.csv",
    log:
        "logs/periodic/periodic_table.log",
    script:
        "../scripts/periodic_table.py"


FINAL_TARGETS.extend(rules.periodic_table.output)
