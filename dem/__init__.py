"""dem: a 2D discrete element laboratory for asphalt concrete (bonded, cohesive and fatigue contact laws).

Units are SI everywhere (m, kg, s, N, Pa, rad). See README.md for sign conventions.
"""
__version__ = "0.1.0"
