# Rules of the rmm stage: the reverberation-matrix model of the layered plate.
#   rmm_response:   results/rmm/response_{case}.csv   (bonded, stf_unit, newtonian_unit,
#                   stf_thick, newtonian_thick, quadratic_thick; see workflow/stf/plate/cases.py)
#   rmm_blast:      results/rmm/blast_{case}.csv + blast_{case}.json  (bonded, stf, newtonian)
#   rmm_dispersion: results/rmm/dispersion.csv   (determinant zeros vs Rayleigh-Lamb roots)
#   rmm_summary:    results/rmm/summary.json     (numbers quoted in the README)
#   rmm_design_map: results/rmm/design_map.csv + design_map_c_sweep.csv (loss factor and
#                   blast absorption vs film thickness, layer material and fluid)
# The STF films read the fitted law (results/fit/law.json, rule fit_viscosity) or whatever
# law files config["rmm"]["interfaces"] names; the study's quadratic is the inline
# comparison law config["rmm"]["workflow"]["comparison_law"]. config["rmm"] is the section as
# stf.config resolved it (plate keys normalised by rmm, frequencies listed). The oscillatory
# law (results/fit/oscillatory_law.json, rule fit_oscillatory_law): the STF responses' films
# with fit.film_law = oscillatory, the design map's film_law = oscillatory rows whenever
# oscillatory.enabled.
from rmm.config import law_files as _rmm_law_files
from stf.plate.cases import BLAST_CASES as _RMM_BLAST_CASES
from stf.plate.cases import RESPONSE_CASES as _RMM_RESPONSE_CASES

_RMM = config["rmm"]
_RMM_LAWS = _rmm_law_files(_RMM)
# the fit's table of laws beside its law file: the law-choice weights of the uncertainty bands
_RMM_MODELS = [
    f"{Path(p).parent}/models.csv" for p in _RMM_LAWS if p == "results/fit/law.json"
]
_RMM_DIR = "results/rmm"
_RMM_OSC_LAW = (
    [rules.fit_oscillatory_law.output.law]
    if periodic_plan.oscillatory_law_available(config)
    else []
)
# the STF response cases' films on the oscillatory law (fit.film_law: oscillatory)
_RMM_FILM_LAW = _RMM_OSC_LAW if config["fit"]["film_law"] == "oscillatory" else []


def _rmm_film_law(case):
    """The oscillatory law file of a response case's STF films ([] for the others)."""
    return _RMM_FILM_LAW if case.startswith("stf_") else []


rule rmm_response:
    input:
        laws=_RMM_LAWS,
        models=_RMM_MODELS,
        oscillatory_law=lambda w: _rmm_film_law(w.case),
        code=import_closure("workflow/scripts/rmm_response.py"),
    output:
        table=f"{_RMM_DIR}/response_{{case}}.csv",
    log:
        "logs/rmm/response_{case}.log",
    benchmark:
        "benchmarks/rmm/response_{case}.tsv"
    wildcard_constraints:
        case="|".join(_RMM_RESPONSE_CASES),
    threads: 1
    resources:
        tasks=1,
    params:
        cfg=_RMM,
        case="{case}",
        oscillatory_law=lambda w: (_rmm_film_law(w.case) or [None])[0],
    script:
        "../scripts/rmm_response.py"


rule rmm_blast:
    input:
        laws=_RMM_LAWS,
        code=import_closure("workflow/scripts/rmm_blast.py"),
    output:
        table=f"{_RMM_DIR}/blast_{{case}}.csv",
        summary=f"{_RMM_DIR}/blast_{{case}}.json",
    log:
        "logs/rmm/blast_{case}.log",
    benchmark:
        "benchmarks/rmm/blast_{case}.tsv"
    wildcard_constraints:
        case="|".join(_RMM_BLAST_CASES),
    threads: 1
    resources:
        tasks=1,
    params:
        cfg=_RMM,
        case="{case}",
    script:
        "../scripts/rmm_blast.py"


rule rmm_dispersion:
    input:
        code=import_closure("workflow/scripts/rmm_dispersion.py"),
    output:
        table=f"{_RMM_DIR}/dispersion.csv",
    log:
        "logs/rmm/dispersion.log",
    threads: 1
    resources:
        tasks=1,
    params:
        cfg=_RMM,
    script:
        "../scripts/rmm_dispersion.py"


rule rmm_design_map:
    input:
        laws=_RMM_LAWS,
        models=_RMM_MODELS,
        oscillatory_law=_RMM_OSC_LAW,
        code=import_closure("workflow/scripts/rmm_design_map.py"),
    output:
        table=f"{_RMM_DIR}/design_map.csv",
        sweep=f"{_RMM_DIR}/design_map_c_sweep.csv",
    log:
        "logs/rmm/design_map.log",
    benchmark:
        "benchmarks/rmm/design_map.tsv"
    threads: 1
    resources:
        tasks=1,
    params:
        cfg=_RMM,
        oscillatory_law=(_RMM_OSC_LAW or [None])[0],
    script:
        "../scripts/rmm_design_map.py"


rule rmm_summary:
    input:
        responses=expand(f"{_RMM_DIR}/response_{{case}}.csv", case=_RMM_RESPONSE_CASES),
        blasts=expand(f"{_RMM_DIR}/blast_{{case}}.json", case=_RMM_BLAST_CASES),
        laws=_RMM_LAWS,
        code=import_closure("workflow/scripts/rmm_summary.py"),
    output:
        summary=f"{_RMM_DIR}/summary.json",
    log:
        "logs/rmm/summary.log",
    threads: 1
    resources:
        tasks=1,
    params:
        cfg=_RMM,
        cases=list(_RMM_RESPONSE_CASES),
        blast_cases=list(_RMM_BLAST_CASES),
    script:
        "../scripts/rmm_summary.py"


FINAL_TARGETS.extend(
    expand(f"{_RMM_DIR}/response_{{case}}.csv", case=_RMM_RESPONSE_CASES)
    + expand(
        f"{_RMM_DIR}/blast_{{case}}.{{ext}}", case=_RMM_BLAST_CASES, ext=["csv", "json"]
    )
    + [f"{_RMM_DIR}/dispersion.csv", f"{_RMM_DIR}/summary.json"]
    + [f"{_RMM_DIR}/design_map.csv", f"{_RMM_DIR}/design_map_c_sweep.csv"]
)
