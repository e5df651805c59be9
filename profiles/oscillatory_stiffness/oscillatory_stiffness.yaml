# Does the oscillatory cell's storage modulus at large amplitude follow the contact stiffness?
# (docs/oscillatory.md, "G' against the contact stiffness"). An overlay of config.yaml run with
# `make oscillatory-stiffness`, i.e.
#   python -m stf.publish --out docs/results/oscillatory_stiffness --tables oscillatory_stiffness \
#     -- .venv/bin/snakemake results/micro/periodic/oscillatory.csv --cores 2 --keep-going \
#     --configfile profiles/oscillatory_stiffness/oscillatory_stiffness.yaml
# (resumable: rerun the same command). It holds only what differs from config.yaml:
# - the production state `frictional` and two stiffer copies of it, stiff2 and stiff4: the
#   contact force scale (contact_force_per_rate and contact_force_floor together, as the
#   convergence matrix's stiffness series) x2 and x4, so that the contacts' stiffness at a given
#   overlap grows at every rate and nothing else changes; they run no steady shear;
# - the published grid's cell and cycles (100 spheres, 12 cycles of which 2 are discarded) at
#   1 kHz and its two largest amplitudes, gamma0 = 0.158 and 1, where contacts carry the stress;
# - cost: a cycle is ~2e5 steps at gamma0 = 0.158 (the squeeze-film step) and ~4e5 at 1 (the
#   contact step, which shortens as 1/sqrt(k): x1.4 and x2 the steps at x2 and x4 where contacts
#   set it), 24-43 CPU-s a cycle at x1 on 100 spheres: 6 runs, ~1.2 CPU-h, ~40 min on 2 cores.
periodic:
  states:
    stiff2: {contact_force_per_rate: 6000.0, contact_force_floor: 2.0, shear_rates_1_per_s: [],
             shear_stresses_pa: []}
    stiff4: {contact_force_per_rate: 12000.0, contact_force_floor: 4.0, shear_rates_1_per_s: [],
             shear_stresses_pa: []}
oscillatory:                     # enabled in config.yaml, at its 1 kHz
  states: [frictional, stiff2, stiff4]
  strain_amplitudes: [0.158, 1.0]
  cycles: 12
  transient_cycles: 2
