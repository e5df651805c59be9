# The dense bidisperse packing every shear run starts from (LAMMPS, reduced units of a).


rule make_packing:
    input:
        code=import_closure("workflow/scripts/packing_make.py"),
        template=LMP_INPUTS / "packing.in",
    output:
        data="results/packing/packing.data",
        summary="results/packing/packing.json",
    log:
        "logs/packing/make_packing.log",
    benchmark:
        "benchmarks/packing/make_packing.tsv"
    threads: config["packing"]["mpi_tasks"]
    resources:
        tasks=config["packing"]["mpi_tasks"],
    params:
        n_particles=config["packing"]["n_particles"],
        seed=config["packing"]["seed"],
        max_overlap=config["packing"]["max_overlap"],
        radius_ratio=config["suspension"]["radius_ratio"],
        volume_ratio=config["suspension"]["volume_ratio"],
        solid_fraction=config["suspension"]["solid_fraction"],
    script:
        "../scripts/packing_make.py"


FINAL_TARGETS.extend(rules.make_packing.output)
