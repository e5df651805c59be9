"""The matched repulsion of the YADE scripts (run by Debian's YADE, system Python).

YADE's LinExponentialPotential, LinExp(x) = k (xe - x0)/xe (x - x0) exp(-x/(xe - x0)) with
x = u/a_m, becomes a near-pure exponential repulsion: with x0 = -X, xe = L - X and
k = F0 (X - L)/(L X), LinExp(x) = -F0 (1 + x/X) exp(-x/L) (negative = repulsive in YADE's sign
convention), i.e. F0 exp(-h/lambda) for X >> x (LAMMPS yukawa/colloid).
"""

BIG_X = 1.0e5


def repulsion_potential(amplitude, length, contact_alpha):
    """LinExponentialPotential for F0 = ``amplitude``, L = ``length`` (fractions of a_m) and the
    roughness contact stiffness factor alpha (alpha kn (eps a_m - u) on the film gap u)."""
    from yade import LinExponentialPotential

    pot = LinExponentialPotential()
    pot.setParameters(-BIG_X, length - BIG_X, amplitude * (BIG_X - length) / (length * BIG_X))
    pot.alpha = contact_alpha
    return pot
