# Configuration of the shear-thickening-fluid workflow.
# Physical values are SI. Edit a value and rerun `snakemake --cores 2`: exactly the
# stages that depend on it rerun. The schema (workflow/schemas/config.schema.yaml)
# gives every key's range; a bad value stops the run before any job starts.

# ---- The suspension: 500 nm silica spheres in polyethylene glycol 200 -----------------
suspension:
  particle_diameter_m: 5.0e-7     # small-species diameter (the study's nominal 500 nm); length unit a = radius
  radius_ratio: 1.4               # large/small radius; bidisperse so the dense packing does not crystallise
  volume_ratio: 1.0               # total large-sphere volume / total small-sphere volume (equal volumes)
  solid_fraction: 0.57            # phi, the original study's value
  particle_density_kg_m3: 2200.0  # amorphous silica
  fluid_viscosity_pa_s: 0.05      # PEG 200 at 25 C
  fluid_density_kg_m3: 1125.0     # PEG 200

# ---- The packing every shear run starts from ---------------------------------------------
packing:
  n_particles: 500                # suspension particles in the periodic cell
  seed: 20261212                  # insertion seed: same seed, same data file
  max_overlap: 0.01               # accept the packing only if every overlap < 1 % of a
  mpi_tasks: 1                    # MPI ranks for the packing job

interactions: {}
numerics: {}
periodic: {}
cone_plate: {}
crosscheck: {}
fit: {}
rmm: {}
figures: {}
