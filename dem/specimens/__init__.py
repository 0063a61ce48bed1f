"""Specimens built on a packing: cracks cut through bonds, boundary bands, notches."""
