"""Reverberation-matrix model (RMM) of a layered elastic plate with STF interfaces.

Plane strain, time factor exp(-i w t), spatial factor exp(i k x), z up, layers bottom to
top (Pao, Su & Tian, J. Sound Vib. 230, 743 (2000)). Interfaces: bonded, frictionless
slip, viscous (sigma_xz = C d(Delta u_x)/dt, Delta = above - below) and STF
(C = eta(gd_eff) / h_f, equivalent-linear iteration; or, on an oscillatory law eta*(w, gamma0)
such as rheology.oscillatory_law.OscillatoryLaw, the complex C* = eta*(w, gamma0) / h_f at
the film's wall strain amplitude). See docs/plate-model.md.

Public API::

    import numpy as np
    import rmm

    steel = rmm.Layer(0.02, 200e9, 0.30, 7850.0)
    law = lambda gd: 0.5 * (1.0 + (gd / 100.0) ** 2)             # any callable eta(gd), Pa s
    plate = rmm.Plate.uniform(steel, 5, rmm.Interface("stf", film_thickness_m=1e-3, law=law))
    res = rmm.frequency_response(plate, np.geomspace(100, 2e4, 40), rmm.Load(amplitude_n_per_m=1e6))
    res.response_per_power, res.dissipated_fraction, res.c_eq, res.effective_rate, res.converged
    blast = rmm.blast_response(plate, rmm.BlastSpec())            # energies: blast.summary()

    cfg = rmm.validate_plate_config(yaml_section)                 # schema rmm/plate.schema.yaml;
                                                                  # ValueError names the field
    model = rmm.build_model(cfg)                                  # plate, load, frequencies, ...
    c = np.full((4, 40), 1.0e7)                                   # interface C (N-1, F), Pa s/m
    rmm.modal_wave(plate, np.geomspace(100, 2e4, 40), c).loss_factor  # modal (beam-test) eta
    rmm.flexural_properties(plate, np.geomspace(100, 2e4, 40), c)    # + decay length, index

Lower level: rmm.system (node matrices, batched solve, determinant, Neumann/ray series with
spectral-radius check), rmm.contour (k-contour), rmm.dispersion (Rayleigh-Lamb roots).
"""

from rmm.blast import BlastResult, BlastSpec, blast_response
from rmm.config import build_model, validate_plate_config
from rmm.contour import ContourSpec
from rmm.flexural_table import flexural_properties
from rmm.modal import modal_wave
from rmm.plate import Interface, Layer, Plate
from rmm.response import (
    FrequencyResponse,
    Load,
    Numerics,
    StfOptions,
    frequency_response,
    harmonic_solve,
)
from rmm.system import NeumannDivergenceError, neumann_solve, solve_fields, spectral_radius

__all__ = [
    "BlastResult",
    "BlastSpec",
    "ContourSpec",
    "FrequencyResponse",
    "Interface",
    "Layer",
    "Load",
    "NeumannDivergenceError",
    "Numerics",
    "Plate",
    "StfOptions",
    "blast_response",
    "build_model",
    "flexural_properties",
    "frequency_response",
    "harmonic_solve",
    "modal_wave",
    "neumann_solve",
    "solve_fields",
    "spectral_radius",
    "validate_plate_config",
]
