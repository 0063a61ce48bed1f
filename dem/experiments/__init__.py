"""Experiments, one module per test: CTT, tension, WST, 4PB fatigue, shear."""
