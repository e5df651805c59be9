# Rules of the fit stage: the micro tables -> every law fitted with errors, scores and the
# check against its data (results/fit/models.csv) -> the chosen law (results/fit/law.json, read
# by rheology.law.load_law) -> the fit's figures.
#   fit_viscosity: results/micro/{geometry}/viscosity.csv (+ flow_curve_stress.csv) -> law.json + models.csv
#   figure_fit: the tables and the law -> results/figures/fit_stress_space.* and fit_flow_curve.*
#   fit_reference: the user's reference_data CSV (optional) -> reference_models.csv
#   fit_oscillatory_law: results/micro/periodic/oscillatory.csv -> oscillatory_law.json, the
#                   complex viscosity eta*(omega, gamma0) of the plate's oscillatory films
#                   (rheology.oscillatory_law; in the target when the stage runs fit.state
#                   at fit.solid_fraction)
_FIT = config["fit"]
_FIT_DIR = "results/fit"
_FIT_PHI = _FIT["solid_fraction"]
# the stress-controlled runs are periodic ones; the cone-plate table is fitted alone
_FIT_TABLES = {"table": f"results/micro/{_FIT['geometry']}/viscosity.csv"}
if _FIT["geometry"] == "periodic":
    _FIT_TABLES["stress_table"] = "results/micro/periodic/flow_curve_stress.csv"


rule fit_viscosity:
    input:
        **_FIT_TABLES,
        code=import_closure("workflow/scripts/fit_viscosity.py"),
    output:
        law=f"{_FIT_DIR}/law.json",
        models=f"{_FIT_DIR}/models.csv",
    log:
        "logs/fit/fit_viscosity.log",
    threads: 1
    resources:
        tasks=1,
    params:
        geometry=_FIT["geometry"],
        state=_FIT["state"],
        phi=_FIT_PHI,
        fluid_viscosity=config["suspension"]["fluid_viscosity_pa_s"],
        model=_FIT["model"],
        criterion=_FIT["criterion"],
        plausibility_factor=_FIT["plausibility_factor"],
        extrapolation=_FIT["extrapolation"],
        stress_law=_FIT["stress_law"],
        comparison_law=config["rmm"]["workflow"]["comparison_law"],
    script:
        "../scripts/fit_viscosity.py"


rule figure_fit:
    input:
        **_FIT_TABLES,
        law=rules.fit_viscosity.output.law,
        models=rules.fit_viscosity.output.models,
        code=import_closure("workflow/scripts/figure_fit.py"),
    output:
        stress=multiext("results/figures/fit_stress_space", ".png", ".svg", ".csv"),
        flow=multiext("results/figures/fit_flow_curve", ".png", ".svg", ".csv"),
    log:
        "logs/fit/figure_fit.log",
    threads: 1
    resources:
        tasks=1,
    params:
        comparison_law=config["rmm"]["workflow"]["comparison_law"],
        state=_FIT["state"],
        frictionless_state=_FIT["stress_law"]["frictionless_state"],
    script:
        "../scripts/figure_fit.py"


FINAL_TARGETS.extend(rules.fit_viscosity.output)
FINAL_TARGETS.extend(rules.figure_fit.output)


if _FIT["reference_data"]:

    rule fit_reference:
        input:
            table=_FIT["reference_data"],
            code=import_closure("workflow/scripts/fit_viscosity.py"),
        output:
            models=f"{_FIT_DIR}/reference_models.csv",
        log:
            "logs/fit/fit_reference.log",
        threads: 1
        resources:
            tasks=1,
        params:
            phi=_FIT_PHI,
            fluid_viscosity=config["suspension"]["fluid_viscosity_pa_s"],
            criterion=_FIT["criterion"],
            plausibility_factor=_FIT["plausibility_factor"],
            relative_error=_FIT["reference_relative_error"],
        script:
            "../scripts/fit_viscosity.py"

    FINAL_TARGETS.extend(rules.fit_reference.output)


rule fit_oscillatory_law:
    input:
        table=rules.oscillatory_table.output.table,
        code=import_closure("workflow/scripts/fit_oscillatory_law.py"),
    output:
        law=f"{_FIT_DIR}/oscillatory_law.json",
    log:
        "logs/fit/fit_oscillatory_law.log",
    threads: 1
    resources:
        tasks=1,
    params:
        phi=_FIT_PHI,
        state=_FIT["state"],
    script:
        "../scripts/fit_oscillatory_law.py"


if periodic_plan.oscillatory_law_available(config):
    FINAL_TARGETS.extend(rules.fit_oscillatory_law.output)
