# Rules of the figures stage: one rule per figure, each from declared TABLE inputs only, PNG + SVG
# under results/figures/, marked for `snakemake --report results/report.html` with a caption in
# workflow/report/<name>.rst. A figure whose producing stage is not in the workflow (its rule is
# not defined, or the stage is disabled in config.yaml) is left out, not faked.
from stf.geometry.periodic import rate_label as _fig_rate_label
from stf.geometry.periodic_plan import state_list as _fig_state_list
from stf.onset_figures import series_stresses as _fig_onset_stresses

# the first solid fraction and seed of the periodic runs, the state and rate the resolved
# config names (stf.config.resolve_config)
_FIG = config["figures"]
_FIG_DIR = "results/figures"
_FIG_PHI = f"{config['periodic']['solid_fractions'][0]:.4f}"
_FIG_SEED = str(config["periodic"]["seeds"][0])
_FIG_STATE = _FIG["state"]
_FIG_RATES = [
    _fig_rate_label(r)
    for r in _fig_state_list(config, _FIG_STATE, "shear_rates_1_per_s")
]
_FIG_PARTICLE_RATE = _fig_rate_label(_FIG["particles_shear_rate_1_per_s"])


# ---- eta(gd): LAMMPS periodic + cone-plate, YADE, the fitted laws, the original quadratic -------
_FIG_VISCOSITY_INPUTS = {}
if rule_defined("periodic_table"):
    _FIG_VISCOSITY_INPUTS["periodic"] = rules.periodic_table.output.table
if rule_defined("cone_plate_table"):
    _FIG_VISCOSITY_INPUTS["cone_plate"] = rules.cone_plate_table.output.table
if rule_defined("crosscheck_table") and config["crosscheck"]["enabled"]:
    _FIG_VISCOSITY_INPUTS["crosscheck"] = rules.crosscheck_table.output.table
if rule_defined("fit_viscosity"):
    _FIG_VISCOSITY_INPUTS["models"] = rules.fit_viscosity.output.models
    _FIG_VISCOSITY_INPUTS["law"] = rules.fit_viscosity.output.law
if config["fit"].get("reference_data"):
    _FIG_VISCOSITY_INPUTS["reference"] = config["fit"]["reference_data"]


if rule_defined("periodic_table"):

    rule figure_viscosity:
        input:
            **_FIG_VISCOSITY_INPUTS,
            code=import_closure("workflow/scripts/figure_viscosity.py"),
        output:
            **figure_outputs("viscosity", "Micro-rheology"),
        log:
            "logs/figures/viscosity.log",
        threads: 1
        resources:
            tasks=1,
        params:
            fluid_viscosity=config["suspension"]["fluid_viscosity_pa_s"],
            comparison_law=config["rmm"]["workflow"]["comparison_law"],
            fit=config["fit"],
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_viscosity.py"

    FINAL_TARGETS.extend([f"{_FIG_DIR}/viscosity.png", f"{_FIG_DIR}/viscosity.svg"])


# ---- particle configuration before shear and at steady shear -------------------------------------
if rule_defined("periodic_shear"):

    rule figure_particles:
        input:
            particles=periodic_files(
                _FIG_PHI, _FIG_SEED, "final_particles", _FIG_STATE, _FIG_PARTICLE_RATE
            )[0],
            pairs=periodic_files(
                _FIG_PHI, _FIG_SEED, "final_pairs", _FIG_STATE, _FIG_PARTICLE_RATE
            )[0],
            code=import_closure("workflow/scripts/figure_particles.py"),
        output:
            **figure_outputs("particles", "Micro-rheology"),
        log:
            "logs/figures/particles.log",
        threads: 1
        resources:
            tasks=1,
        params:
            state=_FIG_STATE,
            shear_rate=float(_FIG_PARTICLE_RATE),
            slab_half_width=_FIG["slab_half_width_a"],
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_particles.py"

    FINAL_TARGETS.extend([f"{_FIG_DIR}/particles.png", f"{_FIG_DIR}/particles.svg"])


# ---- stress (periodic) and torque (cone-plate) time series with the averaging window ------------
if rule_defined("periodic_shear"):
    _FIG_TIMESERIES_INPUTS = {
        "periodic_series": periodic_files(
            _FIG_PHI, _FIG_SEED, "series", _FIG_STATE, _FIG_RATES
        ),
        "periodic_summaries": periodic_files(
            _FIG_PHI, _FIG_SEED, "summary", _FIG_STATE, _FIG_RATES
        ),
    }
    if rule_defined("cone_plate_shear", "cone_plate_table"):
        _fig_cone_rates = [
            _fig_rate_label(r) for r in config["cone_plate"]["shear_rates_1_per_s"]
        ]
        # a comprehension, so that its variables stay out of the Snakefile's globals (cluster
        # executors pass every global to snakemake.utils.format when naming a job script)
        _FIG_TIMESERIES_INPUTS |= {
            key: expand(
                pattern, state=config["cone_plate"]["state"], rate=_fig_cone_rates
            )
            for key, pattern in (
                ("cone_plate_series", rules.cone_plate_shear.output.series),
                ("cone_plate_summaries", rules.cone_plate_shear.output.summary),
            )
        }

    rule figure_timeseries:
        input:
            **_FIG_TIMESERIES_INPUTS,
            code=import_closure("workflow/scripts/figure_timeseries.py"),
        output:
            **figure_outputs("timeseries", "Micro-rheology"),
        log:
            "logs/figures/timeseries.log",
        threads: 1
        resources:
            tasks=1,
        params:
            state=_FIG_STATE,
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_timeseries.py"

    FINAL_TARGETS.extend([f"{_FIG_DIR}/timeseries.png", f"{_FIG_DIR}/timeseries.svg"])


# ---- stress-controlled flow curve through the onset: rate, its fluctuations, its series ---------
_FIG_STRESSES = _fig_state_list(config, _FIG_STATE, "shear_stresses_pa")
if rule_defined("periodic_shear_stress", "periodic_table") and _FIG_STRESSES:
    _FIG_SERIES_STRESSES = [
        _fig_rate_label(s) for s in _fig_onset_stresses(_FIG_STRESSES)
    ]

    rule figure_onset:
        input:
            table=rules.periodic_table.output.stress_table,
            rate_table=rules.periodic_table.output.table,
            series=expand(
                rules.periodic_shear_stress.output.series,
                state=_FIG_STATE,
                phi=_FIG_PHI,
                seed=_FIG_SEED,
                stress=_FIG_SERIES_STRESSES,
            ),
            summaries=expand(
                rules.periodic_shear_stress.output.summary,
                state=_FIG_STATE,
                phi=_FIG_PHI,
                seed=_FIG_SEED,
                stress=_FIG_SERIES_STRESSES,
            ),
            code=import_closure("workflow/scripts/figure_onset.py"),
        output:
            **figure_outputs("onset", "Micro-rheology"),
        log:
            "logs/figures/onset.log",
        threads: 1
        resources:
            tasks=1,
        params:
            state=_FIG_STATE,
            stresses=_FIG_STRESSES,
            phi=_FIG_PHI,
            seed=_FIG_SEED,
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_onset.py"

    FINAL_TARGETS.extend([f"{_FIG_DIR}/onset.png", f"{_FIG_DIR}/onset.svg"])


# ---- oscillatory stage (in the target with oscillatory.enabled): Lissajous curves ---------------
_FIG_OSC = config["oscillatory"]
if _FIG_STATE in _FIG_OSC["states"]:
    from stf.oscillatory_figures import (
        lissajous_amplitudes as _fig_lissajous_amplitudes,
    )

    _FIG_OSC_FREQUENCY = _FIG_OSC["frequencies_hz"][0]
    _FIG_OSC_AMPLITUDES = _fig_lissajous_amplitudes(_FIG_OSC["strain_amplitudes"])
    _FIG_OSC_RUNS = [
        periodic_plan.OSCILLATORY_RUN.format(
            state=_FIG_STATE,
            phi=_FIG_PHI,
            seed=_FIG_SEED,
            frequency=periodic_plan.label(_FIG_OSC_FREQUENCY),
            amplitude=periodic_plan.label(g),
        )
        for g in _FIG_OSC_AMPLITUDES
    ]

    rule figure_lissajous:
        input:
            series=[f"{run}/series.csv" for run in _FIG_OSC_RUNS],
            summaries=[f"{run}/summary.json" for run in _FIG_OSC_RUNS],
            code=import_closure("workflow/scripts/figure_lissajous.py"),
        output:
            **figure_outputs("lissajous", "Micro-rheology"),
        log:
            "logs/figures/lissajous.log",
        threads: 1
        resources:
            tasks=1,
        params:
            state=_FIG_STATE,
            frequency=_FIG_OSC_FREQUENCY,
            amplitudes=_FIG_OSC_AMPLITUDES,
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_lissajous.py"

    if _FIG_OSC["enabled"]:
        FINAL_TARGETS.extend(
            [f"{_FIG_DIR}/lissajous.png", f"{_FIG_DIR}/lissajous.svg"]
        )


rule figure_oscillatory_moduli:
    input:
        table=rules.oscillatory_table.output.table,
        code=import_closure("workflow/scripts/figure_oscillatory_moduli.py"),
    output:
        **figure_outputs("oscillatory_moduli", "Micro-rheology"),
    log:
        "logs/figures/oscillatory_moduli.log",
    threads: 1
    resources:
        tasks=1,
    params:
        phi=float(_FIG_PHI),
        dpi=_FIG["dpi"],
    script:
        "../scripts/figure_oscillatory_moduli.py"


if _FIG_OSC["enabled"]:
    FINAL_TARGETS.extend(
        [f"{_FIG_DIR}/oscillatory_moduli.png", f"{_FIG_DIR}/oscillatory_moduli.svg"]
    )


# ---- plate model: response per input power, blast, dispersion (rmm stage) ----------------------
_FIG_RESPONSE = {  # panel -> case -> label (cases of stf.plate.cases.RESPONSE_CASES)
    "unit": {
        "bonded": "bonded",
        "stf_unit": "STF film",
        "newtonian_unit": "Newtonian film",
    },
    "thick": {
        "bonded": "bonded",
        "stf_thick": "STF film",
        "newtonian_thick": "Newtonian film",
        "quadratic_thick": "STF film, original quadratic law",
    },
}
_FIG_BLAST = {"bonded": "bonded", "stf": "STF film", "newtonian": "Newtonian film"}

if rule_defined("rmm_response"):

    rule figure_plate_response:
        input:
            tables=expand(
                rules.rmm_response.output.table,
                case=sorted({c for cases in _FIG_RESPONSE.values() for c in cases}),
            ),
            code=import_closure("workflow/scripts/figure_plate_response.py"),
        output:
            **figure_outputs("plate_response", "Plate model"),
        log:
            "logs/figures/plate_response.log",
        threads: 1
        resources:
            tasks=1,
        params:
            panels=_FIG_RESPONSE,
            rmm=config["rmm"],
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_plate_response.py"

    FINAL_TARGETS.extend(
        [f"{_FIG_DIR}/plate_response.png", f"{_FIG_DIR}/plate_response.svg"]
    )


if rule_defined("rmm_blast"):

    rule figure_blast:
        input:
            tables=expand(rules.rmm_blast.output.table, case=list(_FIG_BLAST)),
            summaries=expand(rules.rmm_blast.output.summary, case=list(_FIG_BLAST)),
            code=import_closure("workflow/scripts/figure_blast.py"),
        output:
            **figure_outputs("blast", "Plate model"),
        log:
            "logs/figures/blast.log",
        threads: 1
        resources:
            tasks=1,
        params:
            labels=list(_FIG_BLAST.values()),
            rmm=config["rmm"],
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_blast.py"

    FINAL_TARGETS.extend([f"{_FIG_DIR}/blast.png", f"{_FIG_DIR}/blast.svg"])


if rule_defined("rmm_design_map"):

    rule figure_design_map:
        input:
            table=rules.rmm_design_map.output.table,
            sweep=rules.rmm_design_map.output.sweep,
            code=import_closure("workflow/scripts/figure_design_map.py"),
        output:
            **figure_outputs("design_map", "Plate model"),
        log:
            "logs/figures/design_map.log",
        threads: 1
        resources:
            tasks=1,
        params:
            rmm=config["rmm"],
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_design_map.py"

    FINAL_TARGETS.extend([f"{_FIG_DIR}/design_map.png", f"{_FIG_DIR}/design_map.svg"])


if rule_defined("rmm_dispersion"):

    rule figure_dispersion:
        input:
            table=rules.rmm_dispersion.output.table,
            code=import_closure("workflow/scripts/figure_dispersion.py"),
        output:
            **figure_outputs("dispersion", "Plate model", "Validation"),
        log:
            "logs/figures/dispersion.log",
        threads: 1
        resources:
            tasks=1,
        params:
            rmm=config["rmm"],
            dpi=_FIG["dpi"],
        script:
            "../scripts/figure_dispersion.py"

    FINAL_TARGETS.extend([f"{_FIG_DIR}/dispersion.png", f"{_FIG_DIR}/dispersion.svg"])


# ---- the convergence matrix: eta_r against St, 1/k and 1/N (profiles/convergence) -------------
rule figure_convergence:
    input:
        table=rules.convergence_table.output.table,
        code=import_closure("workflow/scripts/figure_convergence.py"),
    output:
        **figure_outputs("convergence", "Micro-rheology"),
    log:
        "logs/figures/convergence.log",
    threads: 1
    resources:
        tasks=1,
    params:
        factors=config["convergence"]["factors"],
        dpi=_FIG["dpi"],
    script:
        "../scripts/figure_convergence.py"
