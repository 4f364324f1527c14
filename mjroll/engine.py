"""Engines and drive train: torque available, ratings, limits, engine failure.

Role
----
The pilot commands torque through the collective (the paper's vertical channel tracks P_GR,
P_TO, P_OEI). This model does not follow a torque command: it says what torque is
**available** and enforces the limits. Each step it takes the power the rotors need, adds the
drive-train losses and accessories, and delivers ``min(required, available)``. The shortfall
(required minus available) is bookkept as **over-torque** (``over_torque``,
``over_torque_time``, ``max_shortfall_pct``); the flight model (:mod:`mjroll.flight`) turns it
into rotor-speed droop, since the rotors then take the missing power from their kinetic energy.

Every number of the engines and the drive train is aircraft data (:class:`EngineParams`, the
data file's ``engine`` section); the figures quoted below are the AH-64A's of
``assets/apache/forces.yaml``.

Number of engines
-----------------
``engine.count`` (N, a whole number >= 2) says how many identical engines there are; each
rating below is per engine. All engines: ``min(N x AEO rating, transmission limit)``. One engine
inoperative (OEI): the failed engine's output decays while the other ``N - 1`` rise to their
OEI rating, ``min(failed output + (N - 1) x OEI rating, transmission limit)``; the contingency
time counts while each survivor delivers more than its 30-min rating. The torque gauge reads
the total (:func:`torque_gauge`, one formula for any N). A single-engine vehicle (N = 1) is
refused: every takeoff procedure of mjroll with a failure (continued, rejected, Category A)
studies flight after one engine fails with the others still driving the rotor, which with one
engine is an autorotation, a different model.

Torque scale [PAPER l.197; DOSSIER s7, s11 gap 9]
-------------------------------------------------
Torque percent is total engine torque on the paper's main-transmission scale: 100 % =
``power_100pct`` at 100 % Nr (AH-64A: 2828 shp, the dual-engine transmission limit); 61 % =
1725 shp is the AH-64A's one-engine contingency rating at SL ISA.
``torque_pct = 100 P / (P_100 * Nr/100)``; at 100 % Nr torque and power percentages are the
same.

Ratings (per engine at SL ISA, torque %; AH-64A values)
-------------------------------------------------------
- AEO per engine: 57 % (the intermediate / 30-min rating, E) -> 114 % for the AH-64A's two
  engines, so the transmission limit (takeoff rating, 100 %) caps AEO at SL ISA.
- OEI contingency (2.5-min): 61 %, usable for at most 150 s of contingency time, then the
  30-min OEI rating (57 %, E). Contingency time counts while the surviving engine delivers more
  than the 30-min rating; when it reaches 150 s the limit drops to the 30-min rating at once.
- Ground roll: a commanded torque level (50 % in the paper), not a rating; stored here so the
  pilot can read it (``rating_torque_pct('ground_roll')``).

The transmission limit is a torque (``transmission_limit_pct`` of the 100 % torque): at a rotor
speed ``Nr`` below 100 % it allows ``Nr`` times the power. The engine ratings are powers.

Lapse with ambient conditions (E)
---------------------------------
``P_avail = P_SL * delta * theta**(-m)``, delta = p/p0, theta = T/T0, m from the data file (0.5)
(the brief's ``P_SL (p/p0) sqrt(T0/T)``). Monotone: falls with pressure altitude and with
temperature at constant pressure (along ISA it goes as theta**(5.256 - m)); equals the rating
at SL ISA. The transmission limit (100 %) caps the AEO total; it is not lapsed.

Engine failure (E)
------------------
``fail_engine(i)``: from the moment of failure the failed engine's output decays from its last
delivered share with tau_f = 0.5 s; each surviving engine's available power rises from its last
delivered share to its OEI limit with tau_s = 0.7 s (first order, exact exponential update,
stable for any dt). Before the failure the N engines share the load equally and their available
power sits at the (lapsed) AEO limit without lag (fast governor).

Required power
--------------
``P_req = (P_main_rotor + P_tail_rotor) / eta_transmission + P_accessories``
(eta = 0.97, accessories 35 shp, E). The rotor powers are shaft powers at constant Omega
(torque x Omega). ``rotor_power_delivered = (P_delivered - P_acc) * eta``.

Limitations
-----------
Rotor speed (droop, governor) is the flight model's (:mod:`mjroll.flight`); no TGT/Ng limits; no single-engine transmission input limit;
no engine-inlet anti-ice or deterioration factor; the lapse law is a simple fit, not the TM
torque-available charts (TM 1-1520-238-10 ch. 7, not digitised).

Symbols: P [W], Q torque [N m], Omega [rad/s], delta, theta [-], tau [s], eta [-].

References: [PAPER] roll_on_takeoff_paper.md (ratings, torque scale); [DOSSIER] apache_data.md
s7, s11 gap 9; 14 CFR 1.1 (rated 2.5-min and 30-min OEI power).
"""

from __future__ import annotations

import math

from mjroll._jit import njit, py_func

P0_SL = 101325.0     # [Pa] ISA sea-level pressure
T0_SL = 288.15       # [K] ISA sea-level temperature

NO_FAILURE = -1


def torque_pct_to_power(torque_pct: float, rotor_speed_pct: float = 100.0, *,
                        power_100pct: float) -> float:
    """Power [W] for a torque [% of the aircraft's torque scale] at rotor speed [% Nr];
    ``power_100pct`` [W] is the power at 100 % torque and 100 % Nr (``EngineParams``)."""
    return torque_pct * 0.01 * power_100pct * rotor_speed_pct * 0.01


def power_to_torque_pct(power: float, rotor_speed_pct: float = 100.0, *,
                        power_100pct: float) -> float:
    """Torque [%] for a power [W] at rotor speed [% Nr] (``power_100pct`` [W] as above)."""
    return 100.0 * power / (power_100pct * rotor_speed_pct * 0.01)


def lapse_factor(pressure: float, temperature: float, temperature_exponent: float) -> float:
    """Available-power lapse delta * theta**(-m) [-] for ambient pressure [Pa] and temperature
    [K]; ``temperature_exponent`` is m [-] (``EngineParams.lapse_temperature_exponent``)."""
    return (pressure / P0_SL) * (temperature / T0_SL) ** (-temperature_exponent)


from mjroll.aircraft_data import EngineParams  # noqa: E402,F401  (the data file's `engine`)


# Packed arrays of the engine kernels (the compiled loop steps them without Python objects):
# parameters ep[EP_*] and state es[ES_*], declared in mjroll.layout (ENGINE_PARAMS,
# ENGINE_STATE).
from mjroll.layout import ENGINE_PARAMS, ENGINE_STATE  # noqa: E402

globals().update(ENGINE_PARAMS.constants())
globals().update(ENGINE_STATE.constants())


@njit
def aeo_available(ep, rotor_speed):
    """All-engines power available [W]: N engines or the transmission torque limit."""
    a = ep[EP_COUNT] * ep[EP_AEO_ENGINE_LIMIT]
    b = ep[EP_TRANS_LIMIT] * rotor_speed
    return a if a < b else b


@njit
def torque_gauge(ep, es, rotor_speed):
    """The cockpit torque gauge: delivered and available engine power over the power that
    100 % torque gives at ``rotor_speed`` [-] (fraction of 100 % Nr), as fractions [-]. The
    one formula of the gauge: the pilot's observation, the history and the summaries read it."""
    scale = ep[EP_P100] * rotor_speed
    return es[ES_POWER_DELIVERED] / scale, es[ES_POWER_AVAILABLE] / scale


@njit
def engine_fail(es, index):
    """Fail engine ``index`` now (a second failure is ignored)."""
    if es[ES_FAILED_ENGINE] != NO_FAILURE:
        return
    es[ES_FAILED_ENGINE] = index
    es[ES_TIME_SINCE_FAILURE] = 0.0
    es[ES_FAILED_OUTPUT] = es[ES_ENGINE_SHARE]
    es[ES_SURVIVOR_AVAILABLE] = es[ES_ENGINE_SHARE]


@njit
def engine_step(ep, es, dt, main_rotor_power, tail_rotor_power, rotor_speed):
    """Advance the engines by ``dt`` [s] with the rotor shaft powers [W] needed (the
    :meth:`Engine.step` physics, on the packed arrays)."""
    es[ES_TIME] += dt
    req = (main_rotor_power + tail_rotor_power) / ep[EP_EFFICIENCY] + ep[EP_ACCESSORY]
    if req < 0.0:
        req = 0.0  # autorotative rotor: the sprag clutches free-wheel; no negative engine power
    es[ES_POWER_REQUIRED] = req
    trans_limit = ep[EP_TRANS_LIMIT] * rotor_speed
    oei30 = ep[EP_OEI30_LIMIT]
    if es[ES_FAILED_ENGINE] == NO_FAILURE:
        avail = aeo_available(ep, rotor_speed)
        delivered = req if req < avail else avail
        es[ES_ENGINE_SHARE] = delivered / ep[EP_COUNT]
    else:
        survivors = ep[EP_COUNT] - 1.0
        es[ES_TIME_SINCE_FAILURE] += dt
        es[ES_FAILED_OUTPUT] *= math.exp(-dt / ep[EP_FAILURE_TC])
        limit = oei30 if es[ES_CONTINGENCY_EXPIRED] != 0.0 else ep[EP_CONT_LIMIT]
        sa = es[ES_SURVIVOR_AVAILABLE]
        sa += (limit - sa) * (1.0 - math.exp(-dt / ep[EP_RISE_TC]))
        if sa > limit:
            sa = limit
        es[ES_SURVIVOR_AVAILABLE] = sa
        avail = es[ES_FAILED_OUTPUT] + survivors * sa
        if avail > trans_limit:
            avail = trans_limit
        delivered = req if req < avail else avail
        survivor_out = (delivered - es[ES_FAILED_OUTPUT]) / survivors   # each survivor
        if survivor_out < 0.0:
            survivor_out = 0.0
        es[ES_ENGINE_SHARE] = survivor_out
        if survivor_out > oei30 * (1.0 + 1e-9) and es[ES_CONTINGENCY_EXPIRED] == 0.0:
            es[ES_CONTINGENCY_USED] += dt
            if es[ES_CONTINGENCY_USED] >= ep[EP_CONT_DURATION]:
                es[ES_CONTINGENCY_USED] = ep[EP_CONT_DURATION]
                es[ES_CONTINGENCY_EXPIRED] = 1.0
                if es[ES_SURVIVOR_AVAILABLE] > oei30:
                    es[ES_SURVIVOR_AVAILABLE] = oei30
    es[ES_POWER_AVAILABLE] = avail
    es[ES_POWER_DELIVERED] = delivered
    rp = (delivered - ep[EP_ACCESSORY]) * ep[EP_EFFICIENCY]
    es[ES_ROTOR_POWER_DELIVERED] = rp if rp > 0.0 else 0.0
    shortfall = req - avail
    over = shortfall > ep[EP_TOL]
    es[ES_OVER_TORQUE] = 1.0 if over else 0.0
    if over:
        es[ES_OVER_TORQUE_TIME] += dt
    if shortfall > 0.0:
        s_pct = 100.0 * shortfall / ep[EP_P100]
        if s_pct > es[ES_MAX_SHORTFALL_PCT]:
            es[ES_MAX_SHORTFALL_PCT] = s_pct


def _state_property(index, kind=float, doc=""):
    def get(self):
        return kind(self.s[index])

    def set_(self, value):
        self.s[index] = value

    return property(get, set_, doc=doc)


class Engine:
    """N-engine power plant with ratings, lapse, failure and over-torque bookkeeping.

    Use: ``eng = Engine(load_aircraft_data().engine, pressure, temperature)``; each step
    ``eng.step(dt, main_rotor_power, tail_rotor_power)``, then read ``eng.torque_pct``,
    ``eng.torque_available_pct``, ``eng.over_torque``, ``eng.contingency_time_used``.
    ``eng.fail_engine(0)`` at the failure event. ``step`` allocates no arrays.

    The state lives in the array ``s`` (indices ``ES_*``) and the parameters in ``p``
    (``EP_*``): the compiled loop (:mod:`mjroll.loop`) steps the same arrays with
    :func:`engine_step` and :func:`engine_fail`, which this class calls too.
    """

    __slots__ = ("params", "lapse", "p", "s")

    def __init__(self, params: EngineParams, pressure: float = P0_SL,
                 temperature: float = T0_SL):
        import numpy as np

        self.params = params
        self.p = ENGINE_PARAMS.zeros()
        self.s = ENGINE_STATE.zeros()
        p100 = params.power_100pct
        self.p[EP_P100] = p100
        self.p[EP_COUNT] = params.count
        self.p[EP_TRANS_LIMIT] = params.transmission_limit_pct * 0.01 * p100
        self.p[EP_TOL] = params.over_torque_tolerance_pct * 0.01 * p100
        self.p[EP_EFFICIENCY] = params.transmission_efficiency
        self.p[EP_ACCESSORY] = params.accessory_power
        self.p[EP_FAILURE_TC] = params.failure_time_constant
        self.p[EP_RISE_TC] = params.oei_rise_time_constant
        self.p[EP_CONT_DURATION] = params.oei_contingency_duration
        self.set_ambient(pressure, temperature)
        self.reset()

    # -- setup ----------------------------------------------------------------------------
    def set_ambient(self, pressure: float, temperature: float) -> None:
        """Set ambient static pressure [Pa] and temperature [K] (recomputes the lapsed limits)."""
        p = self.params
        self.lapse = lapse_factor(pressure, temperature, p.lapse_temperature_exponent)
        p100 = self.p[EP_P100]
        self.p[EP_AEO_ENGINE_LIMIT] = p.aeo_engine_limit_pct * 0.01 * p100 * self.lapse
        self.p[EP_CONT_LIMIT] = p.oei_contingency_pct * 0.01 * p100 * self.lapse
        self.p[EP_OEI30_LIMIT] = p.oei_30min_pct * 0.01 * p100 * self.lapse

    def reset(self) -> None:
        """All engines healthy, timers and flags cleared."""
        self.s[:] = 0.0
        self.s[ES_FAILED_ENGINE] = NO_FAILURE
        self.s[ES_POWER_AVAILABLE] = self._aeo_available()

    @property
    def _p100(self) -> float:
        return float(self.p[EP_P100])

    @property
    def _cont_limit(self) -> float:
        return float(self.p[EP_CONT_LIMIT])

    @property
    def _oei30_limit(self) -> float:
        return float(self.p[EP_OEI30_LIMIT])

    @property
    def _trans_limit(self) -> float:
        return float(self.p[EP_TRANS_LIMIT])

    def _aeo_available(self, rotor_speed: float = 1.0) -> float:
        return min(float(self.p[EP_COUNT] * self.p[EP_AEO_ENGINE_LIMIT]),
                   self._trans_limit * rotor_speed)

    time = _state_property(ES_TIME, doc="[s] engine clock")
    failed_engine = _state_property(ES_FAILED_ENGINE, int, "failed engine index, -1 none")
    time_since_failure = _state_property(ES_TIME_SINCE_FAILURE)
    failed_output = _state_property(ES_FAILED_OUTPUT, doc="[W] failed engine's decaying output")
    survivor_available = _state_property(ES_SURVIVOR_AVAILABLE, doc="[W]")
    engine_share = _state_property(ES_ENGINE_SHARE, doc="[W] per (surviving) engine")
    contingency_time_used = _state_property(ES_CONTINGENCY_USED, doc="[s]")
    contingency_expired = _state_property(ES_CONTINGENCY_EXPIRED, bool)
    power_required = _state_property(ES_POWER_REQUIRED, doc="[W]")
    power_available = _state_property(ES_POWER_AVAILABLE, doc="[W]")
    power_delivered = _state_property(ES_POWER_DELIVERED, doc="[W]")
    rotor_power_delivered = _state_property(ES_ROTOR_POWER_DELIVERED, doc="[W]")
    over_torque = _state_property(ES_OVER_TORQUE, bool)
    over_torque_time = _state_property(ES_OVER_TORQUE_TIME, doc="[s]")
    max_shortfall_pct = _state_property(ES_MAX_SHORTFALL_PCT, doc="[% torque]")

    # -- ratings for the pilot ---------------------------------------------------------------
    def rating_torque_pct(self, rating: str) -> float:
        """Torque [%] of a rating at the current ambient conditions.

        ``'takeoff'`` (AEO: min(N x engine, transmission)), ``'oei_contingency'`` and
        ``'oei_30min'`` (one engine inoperative: min((N - 1) x engine, transmission)),
        ``'ground_roll'`` (the commanded level, capped by takeoff).
        """
        p100 = self._p100
        survivors = self.params.count - 1
        if rating == "takeoff":
            return power_to_torque_pct(self._aeo_available(), power_100pct=p100)
        if rating == "oei_contingency":
            return power_to_torque_pct(min(survivors * self._cont_limit, self._trans_limit),
                                       power_100pct=p100)
        if rating == "oei_30min":
            return power_to_torque_pct(min(survivors * self._oei30_limit, self._trans_limit),
                                       power_100pct=p100)
        if rating == "ground_roll":
            return min(self.params.ground_roll_pct, self.rating_torque_pct("takeoff"))
        raise ValueError(f"unknown rating {rating!r}; allowed: takeoff, oei_contingency, "
                         "oei_30min, ground_roll")

    # -- events and stepping -----------------------------------------------------------------
    def fail_engine(self, index: int = 0) -> None:
        """Fail engine ``index`` (0 .. N - 1) now. A second call is ignored (no double
        failure)."""
        if not 0 <= index < self.params.count:
            raise ValueError(f"engine index {index}: allowed 0 to {self.params.count - 1}")
        py_func(engine_fail)(self.s, index)

    def step(self, dt: float, main_rotor_power: float, tail_rotor_power: float,
             rotor_speed: float = 1.0) -> None:
        """Advance by ``dt`` [s] with the rotor shaft powers [W] needed this step.

        ``rotor_speed`` [-] (fraction of 100 % Nr) scales the transmission limit, which is a
        torque: the power it allows is ``Q_limit Omega``. Updates ``power_required``,
        ``power_available``, ``power_delivered`` [W], the torque percentages, ``over_torque``
        and the contingency timer (:func:`engine_step`).
        """
        py_func(engine_step)(self.p, self.s, float(dt), float(main_rotor_power),
                             float(tail_rotor_power),
                    float(rotor_speed))

    # -- readouts (torque at 100 % Nr) ---------------------------------------------------------
    @property
    def torque_pct(self) -> float:
        """Delivered total torque [%] (the cockpit/transmission torque of the paper)."""
        return 100.0 * self.power_delivered / self._p100

    @property
    def torque_required_pct(self) -> float:
        """Required total torque [%]."""
        return 100.0 * self.power_required / self._p100

    @property
    def torque_available_pct(self) -> float:
        """Available total torque [%]."""
        return 100.0 * self.power_available / self._p100

    @property
    def contingency_time_exceeded(self) -> bool:
        """True if more contingency time was used than allowed (for the 2.5-min check)."""
        return self.contingency_time_used > self.params.oei_contingency_duration + 1e-9
