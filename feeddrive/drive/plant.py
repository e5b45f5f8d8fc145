"""The analog part of a feed drive as arrays of constants, and its exact discretisation.

:class:`DriveArrays` holds the constants of ``B`` parameter sets x ``A`` axes (every
field an array of shape ``(B, A)``, SI units) — the simulator's only view of the
machine. :func:`feeddrive.drive.simulate.drives_from_machine` builds it from the machine
dataclasses of :mod:`feeddrive.machine.params`; :func:`DriveArrays.from_constants` from plain
numbers (tests, other tools).

The analog part between two controller samples (thesis ch. 3, eqs. 3.1-3.16):

- amplifier with tacho feedback: ``Ub = Ka (U - Kth w)``;
- DC motor: ``L di/dt = Ub - R i - Ke w`` (``L = 0``: ``i = (Ub - Ke w) / R``),
  torque ``Kt i``; the amplifier clamps ``|i| <= Imax`` (switchable);
- mechanics at the motor shaft: ``Jt dw/dt = Kt i - B w - Ml``, ``Ml`` the load
  torque (Coulomb friction of the guideways, nut preload and technological force,
  all opposing the motion; see :mod:`feeddrive.drive.simulate`);
- transmission: table position ``dx/dt = Kg w``.

Exact discretisation. With ``U`` held by the DAC (zero-order hold) and ``Ml``
constant over a sub-step of length ``h``, the state ``z = [x, w, i]`` obeys a linear
ODE with constant input, solved exactly by the matrix exponential of the augmented
matrix ``[[A, B], [0, 0]] h`` (Van Loan): ``z(t+h) = Phi z + Gamma [U, Ml]``. This is
exact for any stiffness — the electrical time constant ``L/R`` (about 0.5 ms or
less) is far below the sub-step, and an explicit integrator would need steps of a few
microseconds, an implicit one would damp the current dynamics. The nonlinear parts
(current clamp, Coulomb friction with stiction) are piecewise linear: on each
sub-step one of two linear modes applies (free, or current clamped at ``+-Imax``),
each with its own exact propagator, chosen from the state at the start of the
sub-step. The only approximation is the timing of a mode switch (resolved to one
sub-step). With all nonlinearities off one mode applies throughout, and the result
equals the exact sampled-data (ZOH) response.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from feeddrive.errors import InputError

__all__ = ["DriveArrays", "Propagators", "propagators"]

#: fields that must be > 0, and fields that must be >= 0
_POSITIVE = ("ka", "r_ohm", "kt_nm_per_a", "j_kgm2", "kg_m_per_rad", "imax_a", "blu_m", "umax_v")
_NONNEG = ("kth_v_s_per_rad", "ke_v_s_per_rad", "l_h", "b_nm_s_per_rad", "coulomb_nm",
           "preload_nm", "tech_nm")
_ANY = ("kp_v_per_m", "kd_v_s_per_m", "kff_v_s_per_m")
_FIELDS = _POSITIVE + _NONNEG + _ANY + ("dac_bits",)


@dataclass(frozen=True, kw_only=True, eq=False)
class DriveArrays:
    """Constants of ``B`` parameter sets x ``A`` axes, each an array of shape ``(B, A)``.

    Attributes
    ----------
    axes : tuple of str
        Axis names, length A (``("x", "y")``).
    ka : amplifier gain [-] (thesis 4.3: 8.557).
    kth_v_s_per_rad : tacho constant Kth [V s/rad].
    r_ohm, l_h : armature resistance [ohm] and inductance [H] (0: neglected, eq. 3.8).
    kt_nm_per_a : torque constant Kt [N m/A].
    ke_v_s_per_rad : back-emf constant (the thesis's Kv of the motor) [V s/rad].
    j_kgm2 : total inertia at the motor shaft Jt [kg m²] (eq. 3.35).
    b_nm_s_per_rad : viscous friction B [N m s/rad].
    kg_m_per_rad : transmission Kg, table metres per motor radian.
    imax_a : current limit [A].
    coulomb_nm : guideway Coulomb friction at the motor shaft, ``mu m g p / (2 pi i eta)``.
    preload_nm : nut preload moment Mpr [N m].
    tech_nm : technological force at the motor shaft, ``Frt p / (2 pi i eta)`` [N m].
    blu_m : encoder resolution at the table [m].
    dac_bits : DAC word length n; ``umax_v`` its full scale [V] (``Kc = Umax / 2^(n-1)``).
    kp_v_per_m : proportional gain, volts per metre of following error.
    kd_v_s_per_m : derivative gain, volts per (metre per second) of error rate.
    kff_v_s_per_m : velocity feed-forward, volts per (metre per second) of reference speed.
    """

    axes: tuple[str, ...]
    ka: NDArray[np.float64]
    kth_v_s_per_rad: NDArray[np.float64]
    r_ohm: NDArray[np.float64]
    l_h: NDArray[np.float64]
    kt_nm_per_a: NDArray[np.float64]
    ke_v_s_per_rad: NDArray[np.float64]
    j_kgm2: NDArray[np.float64]
    b_nm_s_per_rad: NDArray[np.float64]
    kg_m_per_rad: NDArray[np.float64]
    imax_a: NDArray[np.float64]
    coulomb_nm: NDArray[np.float64]
    preload_nm: NDArray[np.float64]
    tech_nm: NDArray[np.float64]
    blu_m: NDArray[np.float64]
    dac_bits: NDArray[np.float64]
    umax_v: NDArray[np.float64]
    kp_v_per_m: NDArray[np.float64]
    kd_v_s_per_m: NDArray[np.float64]
    kff_v_s_per_m: NDArray[np.float64]
    labels: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        axes = tuple(str(a) for a in self.axes)
        if not axes:
            raise InputError("axes: expected at least one axis name, got none")
        object.__setattr__(self, "axes", axes)
        arrays = {}
        for name in _FIELDS:
            value = np.asarray(getattr(self, name), dtype=float)
            if value.ndim > 2:
                raise InputError(f"{name}: expected shape (B, A), got {value.shape}")
            arrays[name] = value
        try:
            shape = np.broadcast_shapes((1, len(axes)), *(v.shape for v in arrays.values()))
        except ValueError:
            shapes = {k: v.shape for k, v in arrays.items() if v.ndim}
            raise InputError(
                f"drive constants: shapes do not broadcast to (B, {len(axes)}): {shapes}"
            ) from None
        if len(shape) != 2 or shape[1] != len(axes):
            raise InputError(f"drive constants: expected shape (B, {len(axes)}), got {shape}")
        for name, value in arrays.items():
            value = np.broadcast_to(value, shape).copy()
            value.setflags(write=False)
            if not np.all(np.isfinite(value)):
                raise InputError(f"{name}: expected finite numbers, got {value.ravel()[:4]}")
            if name in _POSITIVE and np.any(value <= 0):
                raise InputError(f"{name}: expected a positive value, got {value.min()!r}")
            if name in _NONNEG and np.any(value < 0):
                raise InputError(f"{name}: expected a value >= 0, got {value.min()!r}")
            object.__setattr__(self, name, value)
        bits = arrays["dac_bits"]
        if np.any((bits < 2) | (bits > 32) | (bits != np.round(bits))):
            raise InputError(f"dac_bits: expected an integer 2..32, got {bits.ravel()[:4]}")
        labels = tuple(str(s) for s in self.labels)
        if labels and len(labels) != shape[0]:
            raise InputError(f"labels: expected {shape[0]} labels (one per set), got {len(labels)}")
        object.__setattr__(self, "labels", labels)

    # ------------------------------------------------------------------ construction
    @classmethod
    def from_constants(cls, *, axes: tuple[str, ...] | list[str] = ("x",),
                       **constants: ArrayLike) -> DriveArrays:
        """Build from numbers or arrays broadcastable to ``(B, A)``.

        Unknown names are rejected (the message lists the valid ones). ``l_h``,
        ``b_nm_s_per_rad``, ``coulomb_nm``, ``preload_nm``, ``tech_nm``,
        ``kd_v_s_per_m`` and ``kff_v_s_per_m`` default to 0.
        """
        unknown = sorted(set(constants) - set(_FIELDS) - {"labels"})
        if unknown:
            raise InputError(f"unknown drive constant {unknown[0]!r}; valid: "
                             f"{', '.join(sorted(_FIELDS))}")
        defaults = dict.fromkeys(("l_h", "b_nm_s_per_rad", "coulomb_nm", "preload_nm",
                                  "tech_nm", "kd_v_s_per_m", "kff_v_s_per_m"), 0.0)
        defaults.update(constants)
        missing = [n for n in _FIELDS if n not in defaults]
        if missing:
            raise InputError(f"missing drive constant {missing[0]!r}")
        return cls(axes=tuple(axes), **defaults)

    @property
    def n_sets(self) -> int:
        """Number of parameter sets B."""
        return int(self.ka.shape[0])

    @property
    def kc_v_per_bit(self) -> NDArray[np.float64]:
        """DAC step Kc = Umax / 2^(n-1) [V/bit] (eq. 3.19)."""
        return self.umax_v / 2.0 ** (self.dac_bits - 1)

    @property
    def k1_rad_per_v_s(self) -> NDArray[np.float64]:
        """Speed-loop gain K1 (eq. 3.15), with ``L`` neglected."""
        den = self.r_ohm * self.b_nm_s_per_rad + self.kt_nm_per_a * self.ke_v_s_per_rad
        return self.ka * self.kt_nm_per_a / (den + self.ka * self.kt_nm_per_a
                                             * self.kth_v_s_per_rad)

    @property
    def tau_s(self) -> NDArray[np.float64]:
        """Speed-loop time constant tau = alpha tau_m (eqs. 3.10-3.13) with this J."""
        den = (self.r_ohm * self.b_nm_s_per_rad + self.kt_nm_per_a * self.ke_v_s_per_rad
               + self.ka * self.kt_nm_per_a * self.kth_v_s_per_rad)
        return self.r_ohm * self.j_kgm2 / den

    @property
    def kv_per_s(self) -> NDArray[np.float64]:
        """Position-loop gain Kv = Kp K1 Kg [1/s]."""
        return self.kp_v_per_m * self.k1_rad_per_v_s * self.kg_m_per_rad

    @property
    def friction_nm(self) -> NDArray[np.float64]:
        """Total motion-opposing load torque at the motor shaft [N m]."""
        return self.coulomb_nm + self.preload_nm + self.tech_nm

    def replace(self, **changes: Any) -> DriveArrays:
        """A copy with some fields changed (``dataclasses.replace``)."""
        return dataclasses.replace(self, **changes)

    @classmethod
    def stack(cls, sets: list[DriveArrays], *, labels: list[str] | None = None) -> DriveArrays:
        """Concatenate parameter sets with the same axes along B."""
        if not sets:
            raise InputError("stack: expected at least one DriveArrays, got none")
        axes = sets[0].axes
        for s in sets:
            if s.axes != axes:
                raise InputError(f"stack: axes differ: {axes} and {s.axes}")
        values = {n: np.concatenate([getattr(s, n) for s in sets], axis=0) for n in _FIELDS}
        lab = tuple(labels) if labels is not None else tuple(
            lb for s in sets for lb in (s.labels or ("",) * s.n_sets))
        return cls(axes=axes, labels=lab if any(lab) else (), **values)

    def to_dict(self) -> dict[str, Any]:
        """JSON-safe: each constant as a nested list ``[set][axis]``."""
        out: dict[str, Any] = {"axes": list(self.axes)}
        for n in _FIELDS:
            out[n] = getattr(self, n).tolist()
        if self.labels:
            out["labels"] = list(self.labels)
        return out


@dataclass(frozen=True, kw_only=True, eq=False)
class Propagators:
    """Exact sub-step propagators of the analog part, flattened over N = B * A channels.

    ``free`` and ``clamped`` are ``(N, 3, 5)``: ``z_new = M @ [x, w, i, u0, Ml]`` where
    ``u0`` is the DAC voltage (free mode) or the clamped current (clamped mode).
    ``current`` (N, 5) gives the free-mode current from the same vector; ``didt``
    (N, 5) is proportional to the free-mode ``di/dt`` (used to leave the clamp).
    """

    h_s: float
    free: NDArray[np.float64]
    clamped: NDArray[np.float64]
    current: NDArray[np.float64]
    didt: NDArray[np.float64]
    has_l: NDArray[np.bool_]


def propagators(drives: DriveArrays, h_s: float) -> Propagators:
    """Matrix exponentials of the free and current-clamped modes for a sub-step ``h_s``.

    Parameters
    ----------
    drives : DriveArrays
        The constants (B, A).
    h_s : float
        Sub-step [s].

    Returns
    -------
    Propagators
        Flattened over the N = B * A channels in C order (set-major).
    """
    f = {n: getattr(drives, n).ravel() for n in _FIELDS}
    n = f["ka"].size
    ka, kth, r, lh = f["ka"], f["kth_v_s_per_rad"], f["r_ohm"], f["l_h"]
    kt, ke, j, b, kg = (f["kt_nm_per_a"], f["ke_v_s_per_rad"], f["j_kgm2"],
                        f["b_nm_s_per_rad"], f["kg_m_per_rad"])
    has_l = lh > 0
    kw = ka * kth + ke  # volts per rad/s fed back through tacho and back-emf
    lsafe = np.where(has_l, lh, 1.0)

    # free mode, augmented 5x5: rows x, w, i, (u0, Ml constant)
    af = np.zeros((n, 5, 5))
    af[:, 0, 1] = kg
    # L = 0: i = (Ka U - kw w) / R substituted
    af[:, 1, 1] = np.where(has_l, -b / j, -(b + kt * kw / r) / j)
    af[:, 1, 2] = np.where(has_l, kt / j, 0.0)
    af[:, 1, 3] = np.where(has_l, 0.0, kt * ka / (r * j))
    af[:, 1, 4] = -1.0 / j
    af[:, 2, 1] = np.where(has_l, -kw / lsafe, 0.0)
    af[:, 2, 2] = np.where(has_l, -r / lsafe, 0.0)
    af[:, 2, 3] = np.where(has_l, ka / lsafe, 0.0)
    # clamped mode: i fixed at u0 = +-Imax
    ac = np.zeros((n, 5, 5))
    ac[:, 0, 1] = kg
    ac[:, 1, 1] = -b / j
    ac[:, 1, 3] = kt / j
    ac[:, 1, 4] = -1.0 / j
    free = np.zeros((n, 3, 5))
    clamped = np.zeros((n, 3, 5))
    if has_l.any():
        free[has_l] = _expm_unique(af[has_l] * h_s)
        clamped[has_l] = _expm_unique(ac[has_l] * h_s)
    # L = 0 channels: the closed form of the two-state system (no expm needed)
    nl0 = ~has_l
    if nl0.any():
        for mat, pole, gain in ((free, af[nl0, 1, 1], af[nl0, 1, 3]),
                                (clamped, ac[nl0, 1, 1], ac[nl0, 1, 3])):
            e, phi1, phi2 = _phis(pole * h_s, h_s)
            block = np.zeros((int(nl0.sum()), 3, 5))
            block[:, 0, 0] = 1.0
            block[:, 0, 1] = kg[nl0] * phi1
            block[:, 0, 3] = kg[nl0] * phi2 * gain
            block[:, 0, 4] = -kg[nl0] * phi2 / j[nl0]
            block[:, 1, 1] = e
            block[:, 1, 3] = phi1 * gain
            block[:, 1, 4] = -phi1 / j[nl0]
            mat[nl0] = block
    # current row: L = 0 has no current state (output only); clamped: i = u0
    free[~has_l, 2, :] = 0.0
    clamped[:, 2, :] = 0.0
    clamped[:, 2, 3] = 1.0
    current = np.zeros((n, 5))
    current[:, 1] = np.where(has_l, 0.0, -kw / r)
    current[:, 2] = np.where(has_l, 1.0, 0.0)
    current[:, 3] = np.where(has_l, 0.0, ka / r)
    didt = np.zeros((n, 5))
    didt[:, 1] = -kw
    didt[:, 2] = -r
    didt[:, 3] = ka
    return Propagators(h_s=h_s, free=np.ascontiguousarray(free),
                       clamped=np.ascontiguousarray(clamped), current=current, didt=didt,
                       has_l=has_l)


def _phis(z: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``exp(z)``, ``h (e^z - 1) / z`` and ``h^2 (e^z - 1 - z) / z^2`` (z = a h), stably.

    For ``|z| < 1e-3`` the last two use their Taylor series (truncation error below
    ``z^4 / 120``, i.e. 1e-14 relative), avoiding the cancellation of the closed forms.
    """
    small = np.abs(z) < 1e-3
    zs = np.where(small, 1.0, z)
    zt = np.where(small, z, 0.0)     # the series only where it is used (no overflow)
    em1 = np.expm1(zs)
    phi1 = np.where(small, h * (1 + zt / 2 + zt**2 / 6 + zt**3 / 24), h * em1 / zs)
    with np.errstate(over="ignore"):   # |z| > 1e154 (an absurd preset): zs**2 = inf, phi2 -> 0
        phi2 = np.where(small, h * h * (0.5 + zt / 6 + zt**2 / 24 + zt**3 / 120),
                        h * h * (em1 - zs) / zs**2)
    return np.exp(z), phi1, phi2


def _expm_unique(mats: np.ndarray) -> np.ndarray:
    """Top three rows of ``expm`` of each (5, 5) matrix, computed once per distinct matrix.

    A sweep over controller gains shares one plant: only distinct plants cost an expm.
    """
    from scipy.linalg import expm

    flat = mats.reshape(mats.shape[0], -1)
    uniq, inverse = np.unique(flat, axis=0, return_inverse=True)
    out = expm(uniq.reshape(-1, 5, 5))[:, :3, :]
    return out[np.ravel(inverse)].copy()
