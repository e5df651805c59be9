"""Rules fit_viscosity (micro table -> law.json + models.csv) and fit_reference (user data)."""

import logging

from stf import fit
from stf.lammps_run import fail_cleanly

snakemake = globals()["snakemake"]
p = snakemake.params
out = snakemake.output

with fail_cleanly(snakemake.log[0]):
    logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, format="%(message)s")
    log = logging.getLogger("fit")
    if snakemake.rule == "fit_reference":
        table = fit.fit_reference(
            snakemake.input.table,
            phi=p.phi,
            eta_f=p.fluid_viscosity,
            relative_error=p.relative_error,
            criterion=p.criterion,
            plausibility_factor=p.plausibility_factor,
        )
        fit.write_csv(table, out.models)
        cols = ["source", "model", "converged", "plausible", "selected", "aic", "message"]
        log.info(table[cols].to_string())
    else:
        chosen, results = fit.run(
            snakemake.input.table,
            out.law,
            model=p.model,
            models_out=out.models,
            state=p.state,
            phi=p.phi,
            fluid_viscosity=p.fluid_viscosity,
            extrapolation=p.extrapolation,
            criterion=p.criterion,
            plausibility_factor=p.plausibility_factor,
            extra={"geometry": p.geometry, "state": p.state},
        )
        for r in results:
            params = r.parameter_text(".6g", "+-")
            status = "converged" if r.converged else "not converged"
            status += "" if r.plausible else ", implausible"
            status += f": {r.message}" if r.message else ""
            log.info(f"{r.model}: AIC={r.aic:.6g} BIC={r.bic:.6g} {params} ({status})")
        log.info(f"chosen: {chosen.model} (model={p.model}, criterion={p.criterion})")
