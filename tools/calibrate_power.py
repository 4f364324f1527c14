"""Joint calibration of the grade-E parameters that set the AH-64A power curve.

One parameter (the induced-power factor kappa) cannot set both the level and the shape of the
power curve. This script fits, with ``scipy.optimize.least_squares`` inside physically
plausible bounds, the estimates (grade E in ``assets/apache/forces.yaml``) that set it:

=================  =============================  ===========  ===============================
parameter          data-file key                  bounds       why these bounds
=================  =============================  ===========  ===============================
kappa_0            main_rotor.induced_power_      1.05-1.30    hover induced-power factor of
                   factor                                      real rotors over uniform inflow,
                                                               ~1.15 (Johnson, Helicopter
                                                               Theory; Leishman, Principles of
                                                               Helicopter Aerodynamics, 2nd ed.)
kappa_mu           main_rotor.induced_power_      0-1.0        kappa grows in edgewise flight
                   factor_mu                                   (NDARC energy method form,
                                                               kappa_0 + k_1 mu + ...); 1.0
                                                               gives +0.3 at mu = 0.3
f_e                fuselage.flat_plate_area_ft2   25-40 ft^2   [DOSSIER] s4 / s11 gap 5:
                                                               30-35 ft^2 clean with pylons,
                                                               +3-6 with stores; UH-60 23.6
download C_D       download.drag_coefficient      hover OGE    [DOSSIER] s4 / s11 gap 5:
                   (area kept at 18.5 m^2)        download     download 5-7 % of thrust,
                                                  4-8 % of T   widened to 4-8 %
delta_0            main_rotor.delta0              0.008-0.011  mean blade profile-drag
                                                               coefficient of helicopter
                                                               sections at zero lift, ~0.009-0.01
                                                               (Leishman; Prouty); delta_2 = 0.3
                                                               is kept (JSBSim/Bramwell form)
=================  =============================  ===========  ===============================

Targets (21,000 lb, SL ISA, out of ground effect), each weighted by 1/sigma (the residual is
``(mjroll - target) / sigma``), sigma set by how firm the number is: the paper's numbers are
firmer than the dossier's momentum-theory estimates.

- TOSS 61 KTAS (100 ft/min on 61 % torque), [PAPER] s V: stated (A), sigma 1 kt.
- V_MIN ~56 KTAS (one-engine level flight on 61 %), [PAPER] s V: inferred from "a liftoff
  airspeed higher than 53 kt ... higher than V_MIN" after a 2-3 kt overshoot (B), sigma 2 kt.
- 45-kt climb on 100 % torque 1200 ft/min, [PAPER] Fig. 5h: the peak of a transient climb read
  from a figure (B), sigma 100 ft/min.
- hover OGE 3000 shp (2950-3050), [DOSSIER] s8 and s11 check 1: a momentum-theory estimate (E),
  sigma 150 shp; the 19,000-lb figure 2650 shp (2600-2700) likewise.
- V_Y ~70 KTAS, [DOSSIER] s8 (65-75) and s11 gap 10: an estimate from a momentum power curve
  (E), sigma 5 kt.

The derived speeds come from :meth:`mjroll.trim.Trimmer.derived_speeds` (the real six-degree-of-
freedom trim), the climb from :meth:`Trimmer.climb_rate_at_torque`, the hover power from
:meth:`Trimmer.trim`. Usage::

    python tools/calibrate_power.py                  # fit from the drafted values
    python tools/calibrate_power.py --evaluate-only  # residual table at the file's values
    python tools/calibrate_power.py --ground-effect-check
    python tools/calibrate_power.py --vehicle NAME   # another vehicle folder (default apache)

It prints each target, its value, mjroll's value and sigma, before and after; paste the fitted
values into the vehicle's force data (``assets/apache/forces.yaml``) with their
``calibrated_to`` (the script prints those too).

``--vehicle`` chooses whose force data and MJCF are evaluated and fitted (resolved through
:mod:`mjroll.vehicles`, so a ``MJROLL_VEHICLES_DIR`` folder works too; an unknown name is one
line and exit 2). The targets, priors, bounds and drafted start values above are the AH-64A's
(its paper and dossier), so for another vehicle they say how far its data are from the
Apache's; a vehicle's own targets would belong in its folder (not done yet).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
import time
import numpy as np
from scipy.optimize import least_squares
from vehicle_arg import add_vehicle_argument, run, shown

from mjroll import units  # noqa: E402
from mjroll.forces import OUT_DOWNLOAD, OUT_MAIN_THRUST
from mjroll.aircraft_data import load_aircraft_data
from mjroll.trim import Trimmer  # noqa: E402
from mjroll.vehicle import Vehicle  # noqa: E402

KT, FPM, FT, LB, HP = units.KT, units.FPM, units.FT, units.LB, units.HP

DOWNLOAD_FRACTION_BOUNDS = (0.04, 0.08)  # hover OGE download / thrust [-]
# The drafted values before this calibration (kappa_0, kappa_mu, f_e [ft^2], download C_D,
# delta_0): the fit starts here, and the download C_D bounds are set here, so that a rerun
# reproduces the calibration whatever the data file holds now.
DRAFTED = (1.13, 0.0, 32.0, 1.3, 0.009)


@dataclasses.dataclass(frozen=True)
class Param:
    name: str
    key: str
    lower: float
    upper: float


PARAMS = [
    Param("kappa_0", "main_rotor.induced_power_factor", 1.05, 1.30),
    Param("kappa_mu", "main_rotor.induced_power_factor_mu", 0.0, 1.0),
    Param("f_e_ft2", "fuselage.flat_plate_area_ft2", 25.0, 40.0),
    Param("download_cd", "download.drag_coefficient", math.nan, math.nan),  # set at run time
    Param("delta0", "main_rotor.delta0", 0.008, 0.011),
]


@dataclasses.dataclass(frozen=True)
class Target:
    name: str
    value: float
    sigma: float
    unit: str
    source: str


TARGETS = [
    Target("toss", 61.0, 1.0, "KTAS", "[PAPER] s V: 100 ft/min on 61 % torque"),
    Target("v_min", 56.0, 2.0, "KTAS", "[PAPER] s V: one-engine level flight on 61 %"),
    Target("climb_45kt", 1200.0, 100.0, "ft/min", "[PAPER] Fig. 5h: 45 KTAS on 100 %"),
    Target("hover_oge_21000", 3000.0, 150.0, "shp", "[DOSSIER] s11 check 1 (2950-3050)"),
    Target("hover_oge_19000", 2650.0, 150.0, "shp", "[DOSSIER] s11 check 1 (2600-2700)"),
    Target("v_y", 70.0, 5.0, "KTAS", "[DOSSIER] s8 (65-75), s11 gap 10"),
    Target("download_pct", 6.0, 1.5, "% of T", "[DOSSIER] s11 gap 5: hover OGE download 5-7 %"),
]

# Weak priors: the drafted estimates with their uncertainty. Without them the fit is a valley
# (kappa_0, kappa_mu, delta_0 and the download trade against each other at equal target
# residuals: two starts end at different parameters with the same targets); the priors pick the
# point of the valley nearest to the drafted values. (index into PARAMS, mean, sigma, source)
PRIORS = [
    (0, 1.15, 0.10, "Johnson, Helicopter Theory: kappa ~1.15; [DOSSIER] s8 uses 1.15"),
    (1, 0.0, 0.5, "no forward-flight increase unless the targets ask for one"),
    (2, 32.0, 6.0, "[DOSSIER] s11 gap 5: 32 ft^2 clean with 4 pylons (+3-6 with stores)"),
    (4, 0.009, 0.0015, "[DOSSIER] s2: Cd0 ~0.009"),
]


def current_values(data) -> np.ndarray:
    """The five parameters as the data file has them (data-file units)."""
    return np.array([data.main_rotor.induced_power_factor,
                     data.main_rotor.induced_power_factor_mu,
                     data.fuselage.flat_plate_area / (FT * FT),
                     data.download.drag_coefficient,
                     data.main_rotor.delta0])


def with_values(data, x):
    """A copy of the aircraft data with the five parameters set to ``x``."""
    main = data.main_rotor.replace(induced_power_factor=float(x[0]),
                                   induced_power_factor_mu=float(x[1]), delta0=float(x[4]))
    fus = dataclasses.replace(data.fuselage, flat_plate_area=float(x[2]) * FT * FT)
    dl = dataclasses.replace(data.download, drag_coefficient=float(x[3]))
    return dataclasses.replace(data, main_rotor=main, fuselage=fus, download=dl)


class Model:
    """Evaluates the targets with the real trim for a parameter vector (cached)."""

    def __init__(self, base_data, vehicle):
        self.base = base_data
        self.vehicle = vehicle
        self.cache = {}
        self.n_eval = 0
        self.use_priors = True

    def trimmer(self, data, weight_lb, wheel=None):
        return Trimmer(weight_lb * LB, 0.0, data=data, vehicle=self.vehicle)

    def download_fraction(self, x):
        """Hover OGE download over thrust at 21,000 lb [-]."""
        res = self.trimmer(with_values(self.base, x), 21000).trim(0.0)
        return res.diagnostics["download"] / res.diagnostics["main_thrust"]

    def outputs(self, x):
        key = tuple(np.round(np.asarray(x, float), 12))
        if key in self.cache:
            return self.cache[key]
        data = with_values(self.base, x)
        t21 = self.trimmer(data, 21000)
        d = t21.derived_speeds(power_curve_speeds=[])
        hover = t21.trim(0.0)
        out = {
            "toss": d["toss"] / KT,
            "v_min": d["v_min"] / KT,
            "v_y": d["v_y"] / KT,
            "minimum_power_speed": d["minimum_power_speed"] / KT,
            "climb_45kt": t21.climb_rate_at_torque(45.0 * KT, 100.0) / FPM,
            "hover_oge_21000": hover.power_required / HP,
            "hover_oge_21000_pct": hover.torque_pct,
            "download_fraction": hover.diagnostics["download"] / hover.diagnostics["main_thrust"],
            "download_pct": 100.0 * hover.diagnostics["download"] / hover.diagnostics["main_thrust"],
            "hover_oge_19000": self.trimmer(data, 19000).trim(0.0).power_required / HP,
        }
        self.cache[key] = out
        self.n_eval += 1
        return out

    def residuals(self, x):
        out = self.outputs(x)
        r = []
        for t in TARGETS:
            v = out[t.name]
            if not math.isfinite(v):  # e.g. no TOSS: a large, finite penalty
                v = t.value + 20.0 * t.sigma
            r.append((v - t.value) / t.sigma)
        if self.use_priors:
            r.extend((x[i] - mean) / sd for i, mean, sd, _ in PRIORS)
        return np.array(r)


def print_table(model, x, title):
    out = model.outputs(x)
    print(f"\n{title}")
    for p, v in zip(PARAMS, x):
        print(f"  {p.name:12s} = {v:9.5f}   ({p.key}, bounds {p.lower:g} .. {p.upper:g})")
    print(f"  {'target':18s} {'value':>9s} {'mjroll':>9s} {'sigma':>7s} {'(m-t)/s':>8s}  source")
    for t in TARGETS:
        v = out[t.name]
        print(f"  {t.name:18s} {t.value:9.1f} {v:9.1f} {t.sigma:7.1f} {(v - t.value) / t.sigma:8.2f}"
              f"  {t.unit}; {t.source}")
    print(f"  (minimum-power speed {out['minimum_power_speed']:.1f} KTAS, hover OGE "
          f"{out['hover_oge_21000_pct']:.1f} % torque)")
    if model.use_priors:
        for i, mean, sd, src in PRIORS:
            print(f"  prior {PARAMS[i].name:12s} {mean:9.4g} {x[i]:9.4g} {sd:7.4g} "
                  f"{(x[i] - mean) / sd:8.2f}  {src}")
    return out


def ground_effect_check(data, vehicle):
    """The targets are out of ground effect; how much would ground effect move the climb?"""
    t = Trimmer(21000 * LB, 0.0, data=data, vehicle=vehicle)
    oge = t.trim(45.0 * KT, 1200.0 * FPM)
    print("\nground-effect check: torque for 1200 ft/min at 45 KTAS, 21,000 lb")
    print(f"  out of ground effect                 {oge.torque_pct:7.2f} %")
    for h_ft in (20.0, 40.0, 74.0):
        r = t.trim(45.0 * KT, 1200.0 * FPM, wheel_height=h_ft * FT)
        print(f"  wheels {h_ft:4.0f} ft up                    {r.torque_pct:7.2f} %  "
              f"(K_G {r.diagnostics['main_kg']:.4f})")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    add_vehicle_argument(ap)
    ap.add_argument("--evaluate-only", action="store_true", help="residual table, no fit")
    ap.add_argument("--ground-effect-check", action="store_true")
    ap.add_argument("--start", type=float, nargs=5, default=None,
                    help="start values kappa_0 kappa_mu f_e_ft2 download_cd delta0 "
                         "(default: DRAFTED)")
    ap.add_argument("--max-nfev", type=int, default=60)
    ap.add_argument("--no-priors", action="store_true",
                    help="targets only (shows the valley: the result depends on the start)")
    ap.add_argument("--diff-step", type=float, default=0.05,
                    help="relative finite-difference step (default 0.05: the derived speeds "
                         "come from bisections and golden sections, and V_Y sits on a flat "
                         "bucket; smaller steps see their plateaus, not the slope)")
    args = ap.parse_args(argv)

    vehicle = Vehicle(model=args.vehicle)
    force_data = vehicle.spec.force_data
    data = load_aircraft_data(force_data)
    model = Model(data, vehicle)
    model.use_priors = not args.no_priors
    x_file = current_values(data)
    x_drafted = np.array(DRAFTED)
    x0 = np.array(args.start) if args.start is not None else x_drafted.copy()

    # download C_D bounds from the hover download fraction (4-8 % of thrust): the fraction is
    # proportional to C_D at a given inflow, so scale from the model's hover trim (drafted)
    frac0 = model.download_fraction(x_drafted)
    per_cd = frac0 / x_drafted[3]
    PARAMS[3] = Param("download_cd", "download.drag_coefficient",
                      DOWNLOAD_FRACTION_BOUNDS[0] / per_cd, DOWNLOAD_FRACTION_BOUNDS[1] / per_cd)
    lower = np.array([p.lower for p in PARAMS])
    upper = np.array([p.upper for p in PARAMS])

    t0 = time.perf_counter()
    before = print_table(model, x_drafted, "at the drafted values (before this calibration)")
    print(f"  (one evaluation: {time.perf_counter() - t0:.1f} s)")
    if np.any(np.abs(x_file - x_drafted) > 1e-12):
        print_table(model, x_file, f"at the values in {shown(force_data)}")
    if args.ground_effect_check:
        ground_effect_check(data, vehicle)
    if args.evaluate_only:
        return 0

    x0 = np.clip(x0, lower + 1e-9, upper - 1e-9)
    scale = upper - lower
    sol = least_squares(model.residuals, x0, bounds=(lower, upper), x_scale=scale,
                        diff_step=np.full(5, args.diff_step), method="trf",
                        max_nfev=args.max_nfev,
                        xtol=1e-4, ftol=1e-4, verbose=1)
    after = print_table(model, sol.x, f"fitted ({model.n_eval} evaluations, cost "
                                      f"{sol.cost:.3f}, status {sol.status}: {sol.message})")
    active = [p.name for p, v, a in zip(PARAMS, sol.x, sol.active_mask) if a != 0]
    print(f"  parameters on a bound: {', '.join(active) if active else 'none'}")
    # sensitivities at the fit: d(target)/d(parameter) x (parameter range) / sigma
    print("  weighted sensitivities (residual change over each parameter's whole range):")
    print("  " + " " * 18 + "".join(f"{p.name:>12s}" for p in PARAMS))
    for i, t in enumerate(TARGETS):
        print(f"  {t.name:18s}" + "".join(f"{sol.jac[i, j] * (upper[j] - lower[j]):12.2f}"
                                          for j in range(len(PARAMS))))

    print(f"\ncalibrated_to strings for {shown(force_data)}:")
    summary = "; ".join(f"{t.name} {t.value:g} {t.unit} (sigma {t.sigma:g}): {after[t.name]:.1f}"
                        f" [before {before[t.name]:.1f}]" for t in TARGETS)
    for p, v0, v in zip(PARAMS, x_file, sol.x):
        print(f"  {p.key}: {v:.4g} (before {v0:.4g})")
    print(f"  targets at 21,000 lb SL ISA unless stated: {summary}")
    return 0


if __name__ == "__main__":
    sys.exit(run(main))
