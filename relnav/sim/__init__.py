"""Small simulated robots for T-R programs: :mod:`relnav.sim.botworld` (N1, N3),
:mod:`relnav.sim.corner_irsim` (N2 on IR-SIM) and :mod:`relnav.sim.corner` (the same
corner world as a fast ray-casting simulator)."""
