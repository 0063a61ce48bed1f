"""Solvers: explicit central differences with local damping (:mod:`dem.solver.explicit`)."""
