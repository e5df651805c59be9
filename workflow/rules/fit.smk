# Rules of the fit stage: the micro table eta(gd) -> every model fitted with errors and
# scores (results/fit/models.csv) -> the chosen law (results/fit/law.json, read by stf.law.load_law).
#   fit_viscosity: results/micro/{geometry}/viscosity.csv -> law.json + models.csv
#   fit_reference: the user's reference_data CSV (optional) -> reference_models.csv
_FIT = config["fit"]
_FIT_DIR = "results/fit"
_FIT_CODE = [
    str(ROOT / "workflow" / "stf" / name) for name in ("fit.py", "viscosity_models.py", "law.py")
]
_FIT_PHI = (
    _FIT["solid_fraction"]
    if _FIT["solid_fraction"] is not None
    else config["suspension"]["solid_fraction"]
)


rule fit_viscosity:
    input:
        table=f"results/micro/{_FIT['geometry']}/viscosity.csv",
        code=_FIT_CODE,
    output:
        law=f"{_FIT_DIR}/law.json",
        models=f"{_FIT_DIR}/models.csv",
    params:
        geometry=_FIT["geometry"],
        state=_FIT["state"],
        phi=_FIT_PHI,
        fluid_viscosity=config["suspension"]["fluid_viscosity_pa_s"],
        model=_FIT["model"],
        criterion=_FIT["criterion"],
        plausibility_factor=_FIT["plausibility_factor"],
        extrapolation=_FIT["extrapolation"],
    threads: 1
    resources:
        tasks=1,
    log:
        "logs/fit/fit_viscosity.log",
    script:
        "../scripts/fit_viscosity.py"


FINAL_TARGETS.extend(rules.fit_viscosity.output)


if _FIT["reference_data"]:

    rule fit_reference:
        input:
            table=_FIT["reference_data"],
            code=_FIT_CODE,
        output:
            models=f"{_FIT_DIR}/reference_models.csv",
        params:
            phi=_FIT_PHI,
            fluid_viscosity=config["suspension"]["fluid_viscosity_pa_s"],
            criterion=_FIT["criterion"],
            plausibility_factor=_FIT["plausibility_factor"],
            relative_error=_FIT["reference_relative_error"],
        threads: 1
        resources:
            tasks=1,
        log:
            "logs/fit/fit_reference.log",
        script:
            "../scripts/fit_viscosity.py"

    FINAL_TARGETS.extend(rules.fit_reference.output)
