# Rules of the convergence matrix (profiles/convergence, docs/convergence.md): the runs of the
# states of convergence.factors (run by the periodic rules) -> convergence.csv, one row per run,
# and extrapolated.csv, per solid fraction and rate or stress the St -> 0, rigid, large-N and
# long-strain limits and the production point's systematic error per factor (stf.convergence).
# Not in the default target: requested by `make convergence`.


rule convergence_table:
    input:
        code=import_closure("workflow/scripts/convergence_table.py"),
        summaries=convergence_summaries,
    output:
        table="results/micro/periodic/convergence.csv",
    log:
        "logs/periodic/convergence_table.log",
    params:
        states=periodic_plan.convergence_states(config),
    script:
        "../scripts/convergence_table.py"


rule convergence_extrapolated:
    input:
        code=import_closure("workflow/scripts/convergence_extrapolated.py"),
        table=rules.convergence_table.output.table,
    output:
        table="results/micro/periodic/extrapolated.csv",
    log:
        "logs/periodic/convergence_extrapolated.log",
    params:
        factors=config["convergence"]["factors"],
        production_state=config["convergence"]["production_state"],
        misfit_level=config["convergence"]["misfit_level"],
    script:
        "../scripts/convergence_extrapolated.py"
