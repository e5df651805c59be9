"""Rule figure_fit: eta_r(sigma) with the fitted stress law and phi_J(sigma), and eta(gd) at the
plate's phi with the law handed to the plate."""

from rheology import figures
from rheology.law import load_law
from stf.run.lammps import fail_cleanly

snakemake = globals()["snakemake"]
inp, out = snakemake.input, snakemake.output

with fail_cleanly(snakemake.log[0]):
    law = load_law(inp.law)
    stress_table = inp.get("stress_table")
    p = snakemake.params
    stress_law = figures.stress_law_from_models(inp.models, p.state, p.frictionless_state)
    stress = figures.stress_space_table(inp.table, stress_table, stress_law)
    figures.save(figures.plot_stress_space(stress), stress, *out.stress)
    flow = figures.flow_curve_table(inp.table, stress_table, law, snakemake.params.comparison_law)
    figures.save(figures.plot_flow_curve(flow), flow, *out.flow)
