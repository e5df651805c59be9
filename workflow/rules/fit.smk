# Rules of the fit stage: the micro table eta(gd) -> every model fitted with errors and
# scores (results/fit/models.csv) -> the chosen law (results/fit/law.json, read by stf.law.load_law).
#   fit_viscosity: results/micro/{geometry}/viscosity.csv -> law.json + models.csv
#   fit_reference: the user's reference_data CSV (optional) -> reference_models.csv
_FIT = config["fit"]
_FIT_DIR = "results/fit"
_FIT_PHI = (
    _FIT["solid_fraction"]
    if _FIT["solid_fraction"] is not None
    else config["suspension"]["solid_fraction"]
)


rule fit_viscosity:
    input:
        table=f"results/micro/{_FIT['geometry']}/viscosity.csv",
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
    script:
        "../scripts/fit_viscosity.py"


FINAL_TARGETS.extend(rules.fit_viscosity.output)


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
