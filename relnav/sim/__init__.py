"""Small simulated robots for T-R programs: :mod:`relnav.sim.botworld` (N1, N3) and
:mod:`relnav.sim.corner` (N2)."""
