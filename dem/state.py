"""State of a 2D DEM model: particles and contacts as structures of arrays.

Everything is SI: m, kg, s, N, rad. Particles are disks of radius r and thickness t (out of plane), so
mass = rho * pi * r^2 * t and the moment of inertia about the axis is m r^2 / 2.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from dem.laws import LINEAR

N_PARAM = 4  #: number of law-specific parameter slots per contact (``Contacts.param``)


@dataclass
class Particles:
    """Structure of arrays, one entry per particle (n entries).

    x, y: centre [m]; theta: rotation [rad]; vx, vy [m/s], omega [rad/s]; r: radius [m];
    thickness: out-of-plane thickness t [m] (scalar); rho: density [kg/m^3] (scalar);
    material: int16 material id of each particle (used to give contacts a material).
    """

    x: np.ndarray
    y: np.ndarray
    r: np.ndarray
    thickness: float = 1.0
    rho: float = 2400.0
    theta: np.ndarray = None
    vx: np.ndarray = None
    vy: np.ndarray = None
    omega: np.ndarray = None
    material: np.ndarray = None

    def __post_init__(self):
        self.x = np.ascontiguousarray(self.x, dtype=np.float64)
        self.y = np.ascontiguousarray(self.y, dtype=np.float64)
        self.r = np.ascontiguousarray(self.r, dtype=np.float64)
        n = self.x.size
        if self.y.size != n or self.r.size != n:
            raise ValueError(f"x, y and r must have one entry per particle, got {n}, {self.y.size}, {self.r.size}")
        if n and not np.all(self.r > 0):
            raise ValueError(f"particle radii must be > 0 m, got min {self.r.min()!r}")
        if not self.thickness > 0:
            raise ValueError(f"thickness must be > 0 m, got {self.thickness!r}")
        if not self.rho > 0:
            raise ValueError(f"rho must be > 0 kg/m^3, got {self.rho!r}")
        for name in ("theta", "vx", "vy", "omega"):
            v = getattr(self, name)
            setattr(self, name, np.zeros(n) if v is None else np.ascontiguousarray(v, dtype=np.float64))
        self.material = (np.zeros(n, dtype=np.int16) if self.material is None
                         else np.ascontiguousarray(self.material, dtype=np.int16))

    @property
    def n(self) -> int:
        return self.x.size

    @property
    def mass(self) -> np.ndarray:
        """rho * pi * r^2 * t [kg]."""
        return self.rho * np.pi * self.r**2 * self.thickness

    @property
    def inertia(self) -> np.ndarray:
        """m r^2 / 2 [kg m^2]."""
        return 0.5 * self.mass * self.r**2

    def copy(self) -> "Particles":
        return Particles(self.x.copy(), self.y.copy(), self.r.copy(), self.thickness, self.rho,
                         self.theta.copy(), self.vx.copy(), self.vy.copy(), self.omega.copy(),
                         self.material.copy())


@dataclass
class Contacts:
    """Structure of arrays, one entry per contact (m entries), sorted by (i, j) with i < j.

    i, j: int64 particle indices; law: int8 law id (:mod:`dem.laws`); material: int16 material id;
    kn, ks: normal and shear stiffness [N/m]; fn, fs: normal and shear force on i [N] (fs accumulated);
    fn_max, fs_max: strengths [N] (bonds); mu: friction coefficient [-]; damage: D [-];
    param: (m, N_PARAM) law state, in the columns each law names (``PARAM``, :mod:`dem.laws.registry`).
    Contacts whose law is not LINEAR (bonds, bars, damaged contacts) are *persistent*: detection keeps
    them even when the particles move apart; fiber bars are added this way without detection.
    """

    i: np.ndarray
    j: np.ndarray
    law: np.ndarray
    kn: np.ndarray
    ks: np.ndarray
    fn: np.ndarray = None
    fs: np.ndarray = None
    fn_max: np.ndarray = None
    fs_max: np.ndarray = None
    mu: np.ndarray = None
    damage: np.ndarray = None
    material: np.ndarray = None
    param: np.ndarray = None

    FIELDS = ("i", "j", "law", "kn", "ks", "fn", "fs", "fn_max", "fs_max", "mu", "damage", "material", "param")

    def __post_init__(self):
        m = np.asarray(self.i).size
        self.i = np.ascontiguousarray(self.i, dtype=np.int64)
        self.j = np.ascontiguousarray(self.j, dtype=np.int64)
        self.law = np.ascontiguousarray(self.law, dtype=np.int8) if np.ndim(self.law) else np.full(m, self.law, np.int8)
        for name in ("kn", "ks", "fn", "fs", "fn_max", "fs_max", "mu", "damage"):
            v = getattr(self, name)
            default = np.inf if name in ("fn_max", "fs_max") else 0.0
            if v is None:
                v = np.full(m, default)
            elif np.ndim(v) == 0:
                v = np.full(m, float(v))
            setattr(self, name, np.ascontiguousarray(v, dtype=np.float64))
        if self.material is None:
            self.material = np.zeros(m, dtype=np.int16)
        elif np.ndim(self.material) == 0:
            self.material = np.full(m, self.material, dtype=np.int16)
        self.material = np.ascontiguousarray(self.material, dtype=np.int16)
        self.param = (np.zeros((m, N_PARAM)) if self.param is None
                      else np.ascontiguousarray(self.param, dtype=np.float64).reshape(m, N_PARAM))
        for name in self.FIELDS:
            if len(getattr(self, name)) != m:
                raise ValueError(f"contact field {name!r} has {len(getattr(self, name))} entries, expected {m}")

    @classmethod
    def empty(cls) -> "Contacts":
        z = np.zeros(0)
        return cls(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros(0, np.int8), z, z)

    @property
    def m(self) -> int:
        return self.i.size

    @property
    def persistent(self) -> np.ndarray:
        return self.law != LINEAR

    def take(self, idx) -> "Contacts":
        return Contacts(**{f: getattr(self, f)[idx] for f in self.FIELDS})

    @staticmethod
    def concat(parts) -> "Contacts":
        return Contacts(**{f: np.concatenate([getattr(p, f) for p in parts]) for f in Contacts.FIELDS})

    def keys(self, n_particles: int) -> np.ndarray:
        return self.i * np.int64(n_particles) + self.j


@dataclass
class Walls:
    """Straight frictionless walls: the half-plane ``nx*x + ny*y >= offset`` is inside (n points inwards).

    A particle closer than its radius is pushed back with ``kn * overlap`` [N]; kn [N/m] per wall.
    """

    nx: np.ndarray = field(default_factory=lambda: np.zeros(0))
    ny: np.ndarray = field(default_factory=lambda: np.zeros(0))
    offset: np.ndarray = field(default_factory=lambda: np.zeros(0))
    kn: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self):
        for name in ("nx", "ny", "offset", "kn"):
            setattr(self, name, np.ascontiguousarray(getattr(self, name), dtype=np.float64))

    @classmethod
    def box(cls, width: float, height: float, kn: float, x0: float = 0.0, y0: float = 0.0) -> "Walls":
        """Four walls enclosing [x0, x0+width] x [y0, y0+height]."""
        return cls(np.array([1.0, -1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0, -1.0]),
                   np.array([x0, -(x0 + width), y0, -(y0 + height)]), np.full(4, float(kn)))

    @property
    def n(self) -> int:
        return self.nx.size
