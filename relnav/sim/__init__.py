"""Simulated robots: :mod:`relnav.sim.botworld` (N1, N3), :mod:`relnav.sim.corner_irsim` (N2 on
IR-SIM) and :mod:`relnav.sim.corner` (the same corner world as a fast ray-casting simulator),
:mod:`relnav.sim.demos` (their scripted teachers' runs as Squish demos), and the metric robot
that drives a navigation run (:mod:`relnav.sim.robot`, with the building's layout in
:mod:`relnav.sim.layout` and the pyrobosim and kinematic drivers in :mod:`relnav.sim.drivers`)."""
