$schema: "https://json-schema.org/draft/2020-12/schema"
title: Configuration of the shear-thickening-fluid workflow
description: >
  Physical values in SI units. Each stage owns one section; unknown keys are errors.
type: object
additionalProperties: false
properties:
  suspension:
    description: the physical suspension (silica spheres in PEG 200)
    type: object
    additionalProperties: false
    default: {}
    properties:
      particle_diameter_m:
        description: diameter of the small species in m (the study's nominal 500 nm); the length unit of the simulations is its radius a
        type: number
        exclusiveMinimum: 0
        maximum: 1.0e-3
        default: 5.0e-7
      radius_ratio:
        description: large/small radius ratio of the bidisperse mixture (1.4 avoids shear crystallisation)
        type: number
        minimum: 1.0
        maximum: 3.0
        default: 1.4
      volume_ratio:
        description: total volume of large spheres / total volume of small spheres
        type: number
        exclusiveMinimum: 0
        maximum: 10.0
        default: 1.0
      solid_fraction:
        description: solid volume fraction phi (dimensionless); above ~0.64 a bidisperse packing jams, 0.74 is the close-packing limit
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 0.64
        default: 0.57
      particle_density_kg_m3:
        description: density of the particles in kg/m^3 (amorphous silica ~2200)
        type: number
        exclusiveMinimum: 0
        maximum: 25000
        default: 2200.0
      fluid_viscosity_pa_s:
        description: Newtonian viscosity of the suspending fluid eta_f in Pa s (PEG 200 at 25 C ~ 0.05)
        type: number
        exclusiveMinimum: 0
        maximum: 1000
        default: 0.05
      fluid_density_kg_m3:
        description: density of the suspending fluid in kg/m^3 (PEG 200 ~ 1125)
        type: number
        exclusiveMinimum: 0
        maximum: 25000
        default: 1125.0
  packing:
    description: the dense bidisperse packing every shear run starts from
    type: object
    additionalProperties: false
    default: {}
    properties:
      n_particles:
        description: number of suspension particles in the periodic packing
        type: integer
        minimum: 20
        maximum: 10000000
        default: 500
      seed:
        description: random seed of the insertion (same seed, same data file)
        type: integer
        minimum: 1
        maximum: 900000000
        default: 20261212
      max_overlap:
        description: largest allowed overlap after relaxation, as a fraction of the small radius
        type: number
        exclusiveMinimum: 0
        maximum: 0.05
        default: 0.01
      mpi_tasks:
        description: MPI ranks of the packing job
        type: integer
        minimum: 1
        maximum: 4096
        default: 1
  # The sections below are owned by their stages (see README): interactions, numerics,
  # periodic, cone_plate, crosscheck, fit, rmm, figures.
  interactions: {type: object, default: {}}
  numerics: {type: object, default: {}}
  periodic: {type: object, default: {}}
  cone_plate: {type: object, default: {}}
  crosscheck: {type: object, default: {}}
  fit: {type: object, default: {}}
  rmm: {type: object, default: {}}
  figures: {type: object, default: {}}
