"""Solvers: the thesis's decoupled moving-load solution and the fully coupled Newmark solver."""
