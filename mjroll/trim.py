"""Steady trim of the full six-degree-of-freedom force model, and the derived speeds.

:func:`trim` finds the four controls and the pitch and roll attitudes for which the rotor,
airframe and gravity forces and moments on the aircraft are zero, in steady straight flight
with no sideslip (heading along the flight path), zero body rates, at a given true airspeed,
climb rate and height (wheel height above the runway, or out of ground effect). The residual
is the force over the weight and the moment over (weight x 1 m); it is solved by
``scipy.optimize.least_squares`` (trust-region, bounded controls) from a hover-like start or a
caller's guess, and a trim counts as found when the largest residual is below 1e-7 (forces
below 1e-7 W). The gear is off the runway in every trim (wheel height > 0): a trim on the
ground is not defined.

Derived speeds for a weight, pressure altitude and temperature, all out of ground effect:

- ``power_curve``: torque required in level flight from hover to 120 kt.
- ``V_MIN``: lowest true airspeed at which one-engine level flight is possible, i.e. where the
  level-flight torque required falls to the one-engine contingency torque (found by bisection
  on the back side of the power curve).
- ``TOSS``: lowest speed at which the one-engine contingency torque gives a 100 ft/min climb.
- ``V_Y``: speed of the best climb rate at the one-engine contingency torque (the climb rate at
  that torque is solved at each speed; the maximum is found by golden-section search).

Torque is the total on the aircraft's torque scale (``EngineParams.power_100pct`` of the data
file, 2828 shp for the AH-64A; ``mjroll.engine``), from the rotor shaft powers plus
transmission losses and accessories, at 100 % rotor speed.

Layers: uses :mod:`mjroll.forces`, :mod:`mjroll.engine`, :mod:`mjroll.atmosphere` and
:class:`mjroll.vehicle.Vehicle` for the MJCF geometry (layers 2-5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mjroll import units
from mjroll.atmosphere import atmosphere
from mjroll.engine import Engine, power_to_torque_pct
from mjroll.forces import CT_COLLECTIVE, CT_LATERAL, CT_LONGITUDINAL, CT_PEDAL, OUT_FORCE, OUT_MAIN_POWER, OUT_MOMENT, OUT_TAIL_POWER, ST_OMEGA_MAIN, ST_OMEGA_TAIL, ST_P, ST_Q, ST_R, ST_R20, ST_R21, ST_R22, ST_RHO, ST_U, ST_V, ST_W, ST_Z, ForceModel
from mjroll.aircraft_data import AircraftData
from mjroll.frames import quat_from_euler, quat_to_matrix
from mjroll.layout import FORCE_OUT, TRIM_RESIDUAL, TRIM_UNKNOWNS

__all__ = ["OGE_HEIGHT", "TRIM_TOLERANCE", "TrimResult", "Trimmer", "TrimFailure",
           "cached_derived_speeds"]

globals().update(TRIM_UNKNOWNS.constants())   # x[X_*]: the unknowns, mjroll.layout
globals().update(TRIM_RESIDUAL.constants())   # r[R_*]: the residual

OGE_HEIGHT = 1.0e4
"""[m] wheel height used for 'out of ground effect' (K_G = 1 to 1e-7)."""

TRIM_TOLERANCE = 1e-7
"""Largest scaled residual (force / weight, moment / (weight x 1 m)) of an accepted trim."""

# bounds on the unknowns and the hover-like start [deg], by name
_BOUNDS_DEG = {"collective": (-5.0, 30.0, 12.0), "longitudinal_cyclic": (-20.0, 20.0, 2.0),
               "lateral_cyclic": (-20.0, 20.0, 0.0), "pedal": (-25.0, 35.0, 10.0),
               "pitch": (-45.0, 45.0, 0.0), "roll": (-45.0, 45.0, -2.0)}
_LOWER, _UPPER, _START = (np.radians([_BOUNDS_DEG[n][j] for n in TRIM_UNKNOWNS.names])
                          for j in range(3))


@dataclass
class TrimResult:
    """One trim point, SI.

    Attributes
    ----------
    trimmed : bool
        True when the residual is below :data:`TRIM_TOLERANCE`.
    collective, longitudinal_cyclic, lateral_cyclic, pedal : float
        Controls [rad] (see :mod:`mjroll.forces`).
    pitch, roll : float
        Attitude [rad] (aerospace sense, nose up and right wing down > 0).
    airspeed, climb_rate, wheel_height : float
        The trim condition [m/s, m/s, m].
    main_rotor_power, tail_rotor_power, power_required : float
        Shaft powers and the total with losses and accessories [W].
    torque_pct : float
        Total torque required on the aircraft's torque scale [%].
    residual : float
        Largest scaled residual [-].
    diagnostics : dict
        The force-model outputs at the trim by their names in
        :data:`mjroll.layout.FORCE_OUT` (``main_thrust`` [N], ``main_power`` [W], ``main_a1``
        [rad], ...; three-vectors ``force``, ``moment``, ``main_moment`` as arrays).
    """

    trimmed: bool
    collective: float
    longitudinal_cyclic: float
    lateral_cyclic: float
    pedal: float
    pitch: float
    roll: float
    airspeed: float
    climb_rate: float
    wheel_height: float
    main_rotor_power: float
    tail_rotor_power: float
    power_required: float
    torque_pct: float
    residual: float
    diagnostics: dict

    @property
    def unknowns(self) -> np.ndarray:
        """The unknowns as the solver's vector (:data:`mjroll.layout.TRIM_UNKNOWNS`)."""
        return np.array([getattr(self, name) for name in TRIM_UNKNOWNS.names])


class Trimmer:
    """Trim and derived-speed calculator for one aircraft, weight and atmosphere.

    Parameters
    ----------
    gross_mass : float
        [kg].
    pressure_altitude : float
        [m].
    temperature : float, optional
        Outside air temperature [K]; default ISA.
    data : AircraftData, optional
        Force-model data; default the vehicle's.
    vehicle : Vehicle, optional
        For the MJCF geometry; built if not given (the bundled vehicle ``model``).
    model : str, optional
        Which bundled vehicle to build when ``vehicle`` is not given (default ``apache``).
    """

    def __init__(self, gross_mass: float, pressure_altitude: float = 0.0, temperature=None,
                 data: AircraftData | None = None, vehicle=None, model: str | None = None):
        if vehicle is None:
            from mjroll.vehicle import Vehicle
            vehicle = Vehicle(model=model)
        self.data = data if data is not None else vehicle.aircraft_data
        self.model = ForceModel(self.data, vehicle.force_geometry())
        gear = vehicle.extended_gear()
        self.wheels_body = gear["wheels"]
        self.cg_offset = gear["cg_offset"]  # whole-aircraft CG from the fuselage origin [m]
        self.tire_radii = vehicle.tire_radii
        self.gross_mass = float(gross_mass)
        self.weight = self.gross_mass * units.G0
        self.atmosphere = atmosphere(pressure_altitude, temperature=temperature)
        self.engine = Engine(self.data.engine, self.atmosphere.pressure, self.atmosphere.temperature)
        st = self.model.state
        st[ST_RHO] = self.atmosphere.density
        st[ST_OMEGA_MAIN] = self.data.main_rotor.omega_nominal
        st[ST_OMEGA_TAIL] = self.data.tail_rotor.omega_nominal

    # ------------------------------------------------------------------ residual
    def set_state(self, x, airspeed, climb_rate, wheel_height):
        """Write the force model's state and controls for the unknowns ``x`` (collective, B1,
        A1, pedal, pitch, roll [rad]) at the trim condition; returns R (body -> world)."""
        m = self.model
        st, c = m.state, m.controls
        c[CT_COLLECTIVE], c[CT_LONGITUDINAL] = x[X_COLLECTIVE], x[X_LONGITUDINAL_CYCLIC]
        c[CT_LATERAL], c[CT_PEDAL] = x[X_LATERAL_CYCLIC], x[X_PEDAL]
        rot = quat_to_matrix(quat_from_euler(x[X_ROLL], x[X_PITCH], 0.0))
        horizontal = math.sqrt(max(airspeed * airspeed - climb_rate * climb_rate, 0.0))
        v_world = np.array([horizontal, 0.0, climb_rate])
        v_body = rot.T @ v_world
        st[ST_U], st[ST_V], st[ST_W] = v_body
        st[ST_P] = st[ST_Q] = st[ST_R] = 0.0
        st[ST_R20], st[ST_R21], st[ST_R22] = rot[2]
        # CG height such that the lowest undeformed tyre is wheel_height above the runway
        low = min(float(rot[2] @ self.wheels_body[k]) - self.tire_radii[k]
                  for k in range(len(self.tire_radii)))
        st[ST_Z] = wheel_height - low
        return rot

    def residual(self, x, airspeed, climb_rate, wheel_height):
        """Scaled force and moment residual (6,) at unknowns ``x``."""
        rot = self.set_state(x, airspeed, climb_rate, wheel_height)
        out = self.model.evaluate()
        g_body = rot.T @ np.array([0.0, 0.0, -self.weight])
        r = np.empty(N_R)
        r[R_FORCE:R_FORCE + 3] = (out[OUT_FORCE:OUT_FORCE + 3] + g_body) / self.weight
        r[R_MOMENT:R_MOMENT + 3] = (out[OUT_MOMENT:OUT_MOMENT + 3]
                                    + np.cross(self.cg_offset, g_body)) / self.weight
        return r

    # ------------------------------------------------------------------ trim
    def trim(self, airspeed: float, climb_rate: float = 0.0, wheel_height: float = OGE_HEIGHT,
             guess=None) -> TrimResult:
        """Trim at true airspeed [m/s], climb rate [m/s] and wheel height [m]."""
        if not (wheel_height > 0.0):
            raise ValueError(f"wheel height {wheel_height} m: a trim needs the gear off the runway (> 0)")
        if abs(climb_rate) > airspeed and airspeed > 0.0:
            raise ValueError(f"climb rate {climb_rate} m/s exceeds the airspeed {airspeed} m/s")
        if airspeed == 0.0 and climb_rate != 0.0:
            airspeed = abs(climb_rate)
        self.model.reset_inflow()
        starts = [np.asarray(guess, float)] if guess is not None else []
        starts.append(_START)
        best = None
        for x0 in starts:
            x0 = np.clip(x0, _LOWER + 1e-9, _UPPER - 1e-9)
            from scipy.optimize import least_squares  # here: a cached run needs no trim

            sol = least_squares(self.residual, x0, args=(airspeed, climb_rate, wheel_height),
                                bounds=(_LOWER, _UPPER), xtol=1e-14, ftol=1e-14, gtol=1e-14,
                                max_nfev=400, method="trf", x_scale=0.1)
            res = float(np.max(np.abs(sol.fun)))
            if best is None or res < best[1]:
                best = (sol.x, res)
            if res < TRIM_TOLERANCE:
                break
        x, res = best
        self.residual(x, airspeed, climb_rate, wheel_height)
        out = self.model.out
        p_main, p_tail = float(out[OUT_MAIN_POWER]), float(out[OUT_TAIL_POWER])
        self.engine.reset()
        self.engine.step(0.0, p_main, p_tail)
        p_req = self.engine.power_required
        diag = FORCE_OUT.as_dict(out)   # by the declared names (mjroll.layout.FORCE_OUT)
        return TrimResult(
            trimmed=res < TRIM_TOLERANCE,
            **{name: float(x[TRIM_UNKNOWNS.offset(name)]) for name in TRIM_UNKNOWNS.names},
            airspeed=float(airspeed), climb_rate=float(climb_rate),
            wheel_height=float(wheel_height), main_rotor_power=p_main, tail_rotor_power=p_tail,
            power_required=p_req,
            torque_pct=power_to_torque_pct(p_req, power_100pct=self.data.engine.power_100pct),
            residual=res, diagnostics=diag)

    # ------------------------------------------------------------------ derived speeds
    def oei_torque_pct(self) -> float:
        """One-engine contingency torque available at this atmosphere [%]."""
        return self.engine.rating_torque_pct("oei_contingency")

    def power_curve(self, speeds, climb_rate: float = 0.0, wheel_height: float = OGE_HEIGHT):
        """Trims along a list of speeds [m/s] (each started from the previous one)."""
        results = []
        guess = None
        for v in speeds:
            r = self.trim(float(v), climb_rate, wheel_height, guess=guess)
            results.append(r)
            if r.trimmed:
                guess = r.unknowns
        return results

    def _torque(self, speed, climb_rate=0.0, guess=None):
        r = self.trim(speed, climb_rate, guess=guess)
        if not r.trimmed:
            raise TrimFailure(f"no trim at {speed / units.KT:.1f} kt, climb "
                              f"{climb_rate / units.FPM:.0f} ft/min (residual {r.residual:.1e})")
        return r.torque_pct

    def _lowest_speed_at_torque(self, torque_pct, climb_rate, v_hi, v_lo=0.5 * units.KT):
        """Bisection for the speed (on the back side) where the torque required = torque_pct."""
        v_lo = max(v_lo, 2.0 * abs(climb_rate))
        f_lo = self._torque(v_lo, climb_rate) - torque_pct
        f_hi = self._torque(v_hi, climb_rate) - torque_pct
        if f_lo <= 0.0:
            return v_lo
        if f_hi > 0.0:
            return math.nan
        for _ in range(40):
            mid = 0.5 * (v_lo + v_hi)
            f = self._torque(mid, climb_rate) - torque_pct
            if f > 0.0:
                v_lo = mid
            else:
                v_hi = mid
            if v_hi - v_lo < 1e-4:
                break
        return 0.5 * (v_lo + v_hi)

    def minimum_power_speed(self, lo=30.0 * units.KT, hi=110.0 * units.KT) -> float:
        """Speed of least level-flight torque [m/s] (golden section)."""
        return _golden(lambda v: self._torque(v), lo, hi)

    def climb_rate_at_torque(self, speed, torque_pct, guess=0.0) -> float:
        """Steady climb rate [m/s] at a true airspeed [m/s] on a given torque [%] (secant)."""
        c0, c1 = guess, guess + 1.0
        f0 = self._torque(speed, c0) - torque_pct
        f1 = self._torque(speed, c1) - torque_pct
        for _ in range(30):
            if f1 == f0:
                break
            c2 = c1 - f1 * (c1 - c0) / (f1 - f0)
            c2 = max(min(c2, 0.9 * speed if speed > 0 else 20.0), -0.9 * speed if speed > 0 else -20.0)
            c0, f0 = c1, f1
            c1 = c2
            f1 = self._torque(speed, c1) - torque_pct
            if abs(f1) < 1e-6:
                break
        return c1

    def derived_speeds(self, power_curve_speeds=None) -> dict:
        """V_MIN, TOSS, V_Y [m/s] at the one-engine contingency torque, and the power curve."""
        oei = self.oei_torque_pct()
        v_bucket = self.minimum_power_speed()
        v_min = self._lowest_speed_at_torque(oei, 0.0, v_bucket)
        toss = self._lowest_speed_at_torque(oei, 100.0 * units.FPM, v_bucket)
        v_y = _golden(lambda v: -self.climb_rate_at_torque(v, oei), 30.0 * units.KT,
                      110.0 * units.KT, tol=0.05)
        if power_curve_speeds is None:
            power_curve_speeds = np.arange(0.0, 121.0, 5.0) * units.KT
        curve = self.power_curve(power_curve_speeds)
        return {"v_min": v_min, "toss": toss, "v_y": v_y, "minimum_power_speed": v_bucket,
                "oei_torque_pct": oei, "power_curve": curve}


class TrimFailure(RuntimeError):
    """A trim needed by a derived speed did not converge."""


_SPEED_KEYS = ("v_min", "toss", "v_y", "minimum_power_speed", "oei_torque_pct")
_MEMO: dict = {}
_CODE_HASH = []


def _code_hash() -> str:
    """Hash of the package's code (every module of mjroll and of its pilots): a derived
    speed depends on the force models, the gear, the vehicle, the layouts they index with and
    the trim, and a list of those files went stale with each split; hashing them all costs a
    recomputation (about 1 s) after an unrelated edit, never a stale speed."""
    if not _CODE_HASH:
        import hashlib
        from pathlib import Path

        h = hashlib.sha256()
        here = Path(__file__).resolve().parent
        for path in sorted([*here.rglob("*.py"), *(here / "controllers").glob("*.py")]):
            h.update(path.relative_to(here).as_posix().encode())
            h.update(path.read_bytes())
        _CODE_HASH.append(h.hexdigest())
    return _CODE_HASH[0]


def cached_derived_speeds(vehicle, data, gross_mass, pressure_altitude, temperature) -> dict:
    """:meth:`Trimmer.derived_speeds` without the power curve (V_MIN, TOSS, V_Y, the
    minimum-power speed [m/s] and the one-engine torque [%]), cached.

    A takeoff needs these before its first step and they cost ~140 trims (about 1 s), the
    same for every takeoff at one weight and atmosphere. The cache key holds everything
    they depend on: the force-model data, the vehicle's MJCF and gear data, the weight,
    pressure altitude and temperature, and the source of the modules that compute them. It
    lives in this process and, as one small JSON file per key, in the cache folder of
    :func:`mjroll.physics_model._cache_dir` (``MJROLL_CACHE_DIR``; ``MJROLL_NO_CACHE=1`` turns
    both off). A failed trim is not cached (it raises each time). A cache file that is not
    exactly these keys with finite numbers is ignored and rewritten.
    """
    import hashlib
    import json
    import os

    from mjroll.physics_model import _cache_dir

    off = bool(os.environ.get("MJROLL_NO_CACHE"))
    h = hashlib.sha256()
    for part in (_code_hash(), repr(data), repr(vehicle.gear_data), vehicle.model_key,
                 repr(float(gross_mass)), repr(float(pressure_altitude)),
                 repr(None if temperature is None else float(temperature))):
        h.update(part.encode())
    key = h.hexdigest()[:32]
    if not off and key in _MEMO:
        return dict(_MEMO[key])
    folder = None if off else _cache_dir()
    path = folder / f"speeds-{key}.json" if folder is not None else None
    if path is not None and path.is_file():
        # a cache file is input too: only an object of exactly these keys with finite
        # numbers is used; anything else (NaN, text, other keys, a torn write) is ignored and
        # rewritten below
        def refuse_constant(name):
            raise ValueError(f"non-finite number {name}")

        try:
            got = json.loads(path.read_text(encoding="utf-8"), parse_constant=refuse_constant)
            if (isinstance(got, dict) and set(got) == set(_SPEED_KEYS)
                    and all(type(v) in (int, float) and math.isfinite(v) for v in got.values())):
                got = {k: float(got[k]) for k in _SPEED_KEYS}
                _MEMO[key] = got
                return dict(got)
        except (OSError, ValueError, RecursionError):
            pass
    trimmer = Trimmer(gross_mass, pressure_altitude, temperature, data=data, vehicle=vehicle)
    d = trimmer.derived_speeds(power_curve_speeds=[])
    got = {k: float(d[k]) for k in _SPEED_KEYS}
    if not off:
        _MEMO[key] = got
        if path is not None:
            tmp = path.with_suffix(f".{os.getpid()}.tmp")
            try:
                tmp.write_text(json.dumps(got))
                os.replace(tmp, path)
            except OSError:
                pass
    return dict(got)


def _golden(f, a, b, tol=0.02):
    """Minimise a unimodal f on [a, b] to within tol [same unit as a, b]."""
    g = (math.sqrt(5.0) - 1.0) / 2.0
    c = b - g * (b - a)
    d = a + g * (b - a)
    fc, fd = f(c), f(d)
    while b - a > tol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return 0.5 * (a + b)
