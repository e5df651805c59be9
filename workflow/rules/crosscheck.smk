# Rules of the crosscheck stage (issue 6): YADE vs LAMMPS with YADE's laws ("matched") on the
# same small relaxed packing, plus the production LAMMPS states on it.
#   crosscheck_packing -> crosscheck_lammps_matched / crosscheck_lammps_production /
#   crosscheck_yade (one job per state and shear rate) -> crosscheck_table
from stf import crosscheck as XC
from stf.periodic import rate_label as _xc_rate_label

_XC = config["crosscheck"]
_XC_RATES = [_xc_rate_label(r) for r in _XC["shear_rates_1_per_s"]]
_XC_STATES = list(_XC["states"])
_XC_PRODUCTION = {m: p for m, p in _XC["production_states"].items() if m in _XC["states"]}
_XC_DIR = "results/crosscheck"
_XC_CODE = str(ROOT / "workflow" / "stf" / "crosscheck.py")


wildcard_constraints:
    xc_state="[A-Za-z][A-Za-z0-9_-]*",
    xc_rate="[0-9][0-9.eE+-]*",


rule crosscheck_packing:
    input:
        template=LMP_INPUTS / "packing.in",
        code=_XC_CODE,
    output:
        data=f"{_XC_DIR}/packing.data",
        csv=f"{_XC_DIR}/packing.csv",
        summary=f"{_XC_DIR}/packing.json",
    params:
        n_particles=_XC["n_particles"],
        seed=_XC["seed"],
        relax_gap=_XC["relax_gap_a"],
        max_overlap=config["packing"]["max_overlap"],
        radius_ratio=config["suspension"]["radius_ratio"],
        volume_ratio=config["suspension"]["volume_ratio"],
        solid_fraction=config["suspension"]["solid_fraction"],
    threads: 1
    resources:
        tasks=1,
    log:
        "logs/crosscheck/packing.log",
    benchmark:
        "benchmarks/crosscheck/packing.tsv"
    script:
        "../scripts/crosscheck_packing.py"


rule crosscheck_lammps_matched:
    input:
        packing=f"{_XC_DIR}/packing.data",
        plugin=PLUGIN_SO,
        template=LMP_INPUTS / "periodic_shear.in",
        forcefield=LMP_INPUTS / "forcefield.in",
        code=_XC_CODE,
    output:
        summary=f"{_XC_DIR}/lammps_matched/{{xc_state}}/rate_{{xc_rate}}/summary.json",
        series=f"{_XC_DIR}/lammps_matched/{{xc_state}}/rate_{{xc_rate}}/series.csv",
    params:
        spec=lambda w: XC.matched_spec(config, w.xc_state, float(w.xc_rate)),
    threads: _XC["mpi_tasks"]
    resources:
        tasks=_XC["mpi_tasks"],
    log:
        "logs/crosscheck/lammps_matched_{xc_state}_{xc_rate}.log",
    benchmark:
        "benchmarks/crosscheck/lammps_matched_{xc_state}_{xc_rate}.tsv"
    script:
        "../scripts/crosscheck_lammps.py"


rule crosscheck_lammps_production:
    input:
        packing=f"{_XC_DIR}/packing.data",
        plugin=PLUGIN_SO,
        template=LMP_INPUTS / "periodic_shear.in",
        forcefield=LMP_INPUTS / "forcefield.in",
        code=_XC_CODE,
    output:
        summary=f"{_XC_DIR}/lammps_production/{{xc_state}}/rate_{{xc_rate}}/summary.json",
        series=f"{_XC_DIR}/lammps_production/{{xc_state}}/rate_{{xc_rate}}/series.csv",
    params:
        spec=lambda w: XC.production_spec(config, w.xc_state, float(w.xc_rate)),
    threads: _XC["mpi_tasks"]
    resources:
        tasks=_XC["mpi_tasks"],
    log:
        "logs/crosscheck/lammps_production_{xc_state}_{xc_rate}.log",
    benchmark:
        "benchmarks/crosscheck/lammps_production_{xc_state}_{xc_rate}.tsv"
    script:
        "../scripts/crosscheck_lammps.py"


rule crosscheck_yade:
    input:
        packing=f"{_XC_DIR}/packing.csv",
        packing_summary=f"{_XC_DIR}/packing.json",
        script=str(ROOT / "workflow" / "yade" / "shear_periodic.py"),
        code=_XC_CODE,
    output:
        params=f"{_XC_DIR}/yade/{{xc_state}}/rate_{{xc_rate}}/params.json",
        series=f"{_XC_DIR}/yade/{{xc_state}}/rate_{{xc_rate}}/series.csv",
        summary=f"{_XC_DIR}/yade/{{xc_state}}/rate_{{xc_rate}}/summary.json",
    params:
        spec=lambda w: XC.matched_spec(config, w.xc_state, float(w.xc_rate)),
        yade=lambda w: XC.yade_parameters(
            XC.matched_spec(config, w.xc_state, float(w.xc_rate)), config["crosscheck"]
        ),
    threads: _XC["yade_threads"]
    resources:
        tasks=1,
        runtime=int(_XC["yade_timeout_s"] / 60) + 5,
    log:
        "logs/crosscheck/yade_{xc_state}_{xc_rate}.log",
    benchmark:
        "benchmarks/crosscheck/yade_{xc_state}_{xc_rate}.tsv"
    script:
        "../scripts/crosscheck_yade.py"


rule crosscheck_table:
    input:
        lammps=expand(
            f"{_XC_DIR}/lammps_matched/{{s}}/rate_{{r}}/summary.json", s=_XC_STATES, r=_XC_RATES
        ),
        yade=expand(f"{_XC_DIR}/yade/{{s}}/rate_{{r}}/summary.json", s=_XC_STATES, r=_XC_RATES),
        production=expand(
            f"{_XC_DIR}/lammps_production/{{s}}/rate_{{r}}/summary.json",
            s=sorted(set(_XC_PRODUCTION.values())),
            r=_XC_RATES,
        ),
        code=_XC_CODE,
    output:
        table=f"{_XC_DIR}/crosscheck.csv",
        png=report(
            "results/figures/crosscheck_parity.png",
            caption="../report/crosscheck_parity.rst",
            category="Micro-rheology",
        ),
        svg="results/figures/crosscheck_parity.svg",
        timings="benchmarks/crosscheck/timings.csv",
    params:
        production_states=_XC_PRODUCTION,
        tolerance=_XC["agreement_tolerance"],
    threads: 1
    log:
        "logs/crosscheck/table.log",
    script:
        "../scripts/crosscheck_table.py"


if _XC["enabled"]:
    FINAL_TARGETS.extend(rules.crosscheck_table.output)
