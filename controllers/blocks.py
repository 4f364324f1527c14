"""Discrete-time building blocks of the paper pilot: pilot filter, lags, limiters, PID, schedules.

Every block runs at a fixed time step ``dt`` [s] given when it is built. ``step`` takes the
input held over the next step, advances the block by ``dt`` and returns the new output.
``step`` is scalar arithmetic on the block's packed float array (see "Packed state" below:
the same kernels the compiled pilot runs): it allocates no containers and costs a few
microseconds. Anything expensive (matrix exponentials) is done once, at construction. ``reset`` puts a block into a known steady state.

Sampling convention
-------------------
Call ``k`` (k = 0, 1, ...) gets the input ``u_k``. The block holds it over
``[k dt, (k+1) dt)`` (zero-order hold, ZOH) and returns the output at the **end** of that
interval, ``y_{k+1} = y((k+1) dt)``. (This is the left limit if the block has a direct
feedthrough term.) For a step input applied at call 0, the value returned by call ``k`` is the
continuous step response at ``t = (k+1) dt``, exactly: for piecewise-constant inputs a ZOH
discretisation has no discretisation error.

BiodynamicFilter: McRuer-Krendel pilot
--------------------------------------
::

    H_P(s) = exp(-tau_P s) (T_L s + 1) / ((T_I s + 1)(T_N s + 1))

tau_P is the effective time delay, T_L the lead, T_I the lag (lag-lead compensation) and T_N
the neuromuscular lag. DC gain: H_P(0) = 1.

*Delay.* A ring buffer of ``n = floor(tau_P/dt + 0.5)`` samples (round to the nearest
integer, halves rounded up; a tiny relative tolerance absorbs binary rounding, so that
0.1 s / 0.004 s gives 25). The delay actually simulated is ``n dt``. ``tau_P = 0`` gives
``n = 0``, no buffer. The input reaches the rational part ``n`` calls later:
``w_k = u_{k-n}``.

*Rational part.* With ``T_1 = min(T_I, T_N)`` and ``T_2 = max(T_I, T_N)`` it is a cascade of
a lag and a lead-lag, as a 2-state system ``x' = A x + B w``, ``y = C x + D w``::

    x1' = (w - x1) / T_1                          A = [[-1/T_1,     0 ],
    x2' = (x1 - x2) / T_2                              [ 1/T_2, -1/T_2]]
    y   = (T_L/T_2) x1 + (1 - T_L/T_2) x2         B = [1/T_1, 0]^T,  D = 0
                                                  C = [T_L/T_2, 1 - T_L/T_2]

The steady state for a constant input ``w`` is ``x = x_ss w`` with ``x_ss = [1, 1]``, and
``y = w``. If ``T_1 = 0`` (only one lag) the part is first order,
``(T_L s + 1)/(T_2 s + 1)``::

    x1' = (w - x1) / T_2,   y = (1 - T_L/T_2) x1 + (T_L/T_2) w,   x_ss = [1, 0]

(the second state is unused: zero row in A, zero in B and C). If both lags are zero the part
is the gain 1 (``T_L`` must then be 0, else H_P is improper and ``ValueError`` is raised).

*Exact ZOH discretisation* (the ZOH equivalent)::

    x_{k+1} = Ad x_k + Bd w_k,     Ad = expm(A dt),
                                   Bd = int_0^dt expm(A s) ds B = (I - Ad) x_ss
    y_{k+1} = C x_{k+1} + D w_k

The identity ``Bd = A^-1 (Ad - I) B = (I - Ad) x_ss`` (from ``A x_ss = -B``) needs no
partial fractions, so equal lags (T_I = T_N, repeated pole, Jordan block) need no special
case, and it makes the discrete DC gain 1 to rounding. ``Ad`` comes from
``scipy.linalg.expm`` once, at construction; the step is scalar multiply-adds.

*Frequency response.* Relative to the continuous H_P(j w), the sampled filter (outputs time-
stamped at ``(k+1) dt``) adds the ZOH's half-sample lag ``exp(-j w dt/2)`` and the sinc
magnitude ``sin(w dt/2)/(w dt/2)``; the delay is ``n dt`` instead of tau_P.

LowPass
-------
``T y' = u - y``, exact ZOH: ``y_{k+1} = a y_k + (1 - a) u_k``, ``a = exp(-dt/T)``; T = 0
gives a = 0, a pass-through.

RateLimiter
-----------
``y_{k+1} = y_k + clamp(u_k - y_k, -r dt, r dt)``; r = inf passes the input through.

PID (parallel form, derivative on the measurement)
--------------------------------------------------
With g the global ``gain_scale``, e the error and ``u_raw`` the unsaturated output::

    u_raw_k = g kp e_k + I_k + D_k,                 u_k = clamp(u_raw_k, out_min, out_max)
    I_{k+1} = clamp(I_k + g ki e_k dt, -I_max, I_max)   (forward Euler, after the output)

*Conditional integration* (anti-windup): the integrator is frozen for the step when
``u_raw_k >= out_max`` and ``ki e_k > 0``, or ``u_raw_k <= out_min`` and ``ki e_k < 0``, that
is when the output is saturated and integrating would push it further in. The integrator
always stays in [-I_max, I_max] (``integrator_limit``; by default the output range
[out_min, out_max]). ``I`` is stored already multiplied by the gains, so changing kp, ki, kd or
``gain_scale`` between steps does not bump the output through the integral term.

*Derivative.* If the caller passes the measured rate ``m'`` of the controlled variable
(error = reference - measurement), ``D_k = -g kd m'_k`` (no derivative kick on reference
steps). Otherwise the error goes through ``kd s/(T_f s + 1)``: the low-pass state
``z' = (e - z)/T_f`` (so z' *is* the filtered derivative) is advanced exactly,
``z_{k+1} = a z_k + (1 - a) e_k`` with ``a = exp(-dt/T_f)``, and
``D_k = g kd (z_{k+1} - z_k)/dt``, the exact mean over the step of the continuous filtered
derivative. T_f = 0 gives the backward difference ``(e_k - e_{k-1})/dt``; nothing divides by
T_f.

GainSchedule
------------
``k(h) = k0 + (k1 - k0) (h - h0)/(h1 - h0)`` for h0 < h < h1, k0 below h0, k1 above h1.

Packed state (one law for the Python blocks and the compiled pilot)
-------------------------------------------------------------------
The state and coefficients of a PID, a biodynamic filter and a low-pass live in a float array
with the layout declared below (``P_*``, ``F_*``, ``L_*``, from a base index ``b``); their
``reset``/``step`` laws are the numba kernels :func:`pid_reset`, :func:`pid_step`,
:func:`filter_reset`, :func:`filter_step`, :func:`lowpass_reset`, :func:`lowpass_step` on
``(s, b, ...)``. A compiled pilot (:mod:`controllers.paper_kernel`) packs its blocks one after
another into its state array and calls the kernels inside its own; the classes below hold
one block's array (``.state``) and call the same kernels' plain-Python bodies. The classes'
constructors do the design (checks, ZOH coefficients), once.

Symbols: dt time step [s]; tau_P delay [s]; T_L, T_I, T_N, T, T_f time constants [s]; r rate
[unit/s]; kp [out/err], ki [out/(err s)], kd [out s/err]; h wheel height [m].

References: McRuer, D. T. and Krendel, E. S., "Mathematical Models of Human Pilot Behavior",
AGARDograph 188, 1974; Franklin, Powell and Workman, *Digital Control of Dynamic Systems*,
3rd ed., ch. 4 and 6 (ZOH equivalents); Astrom and Hagglund, *Advanced PID Control*, 2006,
ch. 3 (derivative filtering, anti-windup).
"""

from __future__ import annotations

import functools
import math

import numpy as np

from mjroll._jit import njit, py_func
from mjroll.layout import Layout

__all__ = [
    "BiodynamicFilter",
    "GainSchedule",
    "LowPass",
    "PID",
    "RateLimiter",
    "clamp",
    "filter_reset",
    "filter_step",
    "lowpass_reset",
    "lowpass_step",
    "pid_reset",
    "pid_step",
]

# ------------------------------------------------------------------ packed layouts
PID_LAYOUT = Layout("PID block", (
    "kp", "ki", "kd", "omin", "omax", "ilo", "ihi", "a", "b", "dt", "invdt", "gs",
    "i", "z", "out", "sat",
), prefix="P_", size_const="PID_SIZE")
"""PID: gains, output limits, integrator limits, derivative filter ``a``/``b``, dt, 1/dt,
gain scale; then the state: integrator, derivative-filter state, output, saturated (0/1)."""
FILTER_LAYOUT = Layout("biodynamic filter head", (
    "n", "idx", "x1", "x2", "out", "a11", "a12", "a21", "a22", "b1", "b2", "c1", "c2", "d",
    "xs1", "xs2",
), prefix="F_", size_const="FILTER_HEAD")
"""Biodynamic filter: delay samples n, ring index, states, output, ZOH coefficients, steady
state; the ``n`` samples of the delay line follow the head (``FILTER_HEAD + n`` entries)."""
LOWPASS_LAYOUT = Layout("low-pass", ("out", "a", "b"), prefix="L_", size_const="LOWPASS_SIZE")
"""Low-pass: output, ``a = exp(-dt/T)``, ``b = 1 - a``."""
globals().update(PID_LAYOUT.constants())
globals().update(FILTER_LAYOUT.constants())
globals().update(LOWPASS_LAYOUT.constants())


# ------------------------------------------------------------------ the laws (kernels)
@njit
def clamp(x: float, lo: float, hi: float) -> float:
    """Limit ``x`` to ``[lo, hi]``.

    Parameters
    ----------
    x : float
        Value.
    lo, hi : float
        Lower and upper limits, ``lo <= hi`` (not checked; with ``lo > hi`` the result is
        ``lo`` or ``hi``). Infinite limits are allowed.

    Returns
    -------
    float
        ``lo`` if ``x < lo``, ``hi`` if ``x > hi``, else ``x`` (NaN passes through).
    """
    if x < lo:
        return lo
    if x > hi:
        return hi
    return x


@njit
def pid_reset(s, b, output, error, rate):
    """:meth:`PID.reset` on the PID packed at ``s[b:]``."""
    g = s[b + P_GS]
    i = output - g * s[b + P_KP] * error + g * s[b + P_KD] * rate
    s[b + P_I] = clamp(i, s[b + P_ILO], s[b + P_IHI])
    s[b + P_Z] = error
    s[b + P_OUT] = clamp(output, s[b + P_OMIN], s[b + P_OMAX])
    s[b + P_SAT] = 0.0


@njit
def pid_step(s, b, error, use_rate, rate):
    """:meth:`PID.step` on the PID packed at ``s[b:]``; ``use_rate`` False: the filtered
    derivative of the error (``rate`` unused)."""
    g = s[b + P_GS]
    z = s[b + P_Z]
    z_new = s[b + P_A] * z + s[b + P_B] * error
    s[b + P_Z] = z_new
    if use_rate:
        d_term = -g * s[b + P_KD] * rate
    else:
        d_term = g * s[b + P_KD] * (z_new - z) * s[b + P_INVDT]
    i = s[b + P_I]
    u_raw = g * s[b + P_KP] * error + i + d_term
    di = g * s[b + P_KI] * error * s[b + P_DT]
    if u_raw >= s[b + P_OMAX]:
        u = s[b + P_OMAX]
        s[b + P_SAT] = 1.0
        if di > 0.0:
            di = 0.0
    elif u_raw <= s[b + P_OMIN]:
        u = s[b + P_OMIN]
        s[b + P_SAT] = 1.0
        if di < 0.0:
            di = 0.0
    else:
        u = u_raw
        s[b + P_SAT] = 0.0
    i += di
    if i > s[b + P_IHI]:
        i = s[b + P_IHI]
    elif i < s[b + P_ILO]:
        i = s[b + P_ILO]
    s[b + P_I] = i
    s[b + P_OUT] = u
    return u


@njit
def filter_reset(s, b, value):
    """:meth:`BiodynamicFilter.reset` on the filter packed at ``s[b:]``."""
    n = int(s[b + F_N])
    for j in range(n):
        s[b + FILTER_HEAD + j] = value
    s[b + F_IDX] = 0.0
    s[b + F_X1] = s[b + F_XS1] * value
    s[b + F_X2] = s[b + F_XS2] * value
    s[b + F_OUT] = value


@njit
def filter_step(s, b, u):
    """:meth:`BiodynamicFilter.step` on the filter packed at ``s[b:]``."""
    n = int(s[b + F_N])
    if n:
        i = int(s[b + F_IDX])
        w = s[b + FILTER_HEAD + i]
        s[b + FILTER_HEAD + i] = u
        i += 1
        s[b + F_IDX] = 0.0 if i == n else float(i)
    else:
        w = u
    x1 = s[b + F_X1]
    x2 = s[b + F_X2]
    x1n = s[b + F_A11] * x1 + s[b + F_A12] * x2 + s[b + F_B1] * w
    x2n = s[b + F_A21] * x1 + s[b + F_A22] * x2 + s[b + F_B2] * w
    s[b + F_X1] = x1n
    s[b + F_X2] = x2n
    y = s[b + F_C1] * x1n + s[b + F_C2] * x2n + s[b + F_D] * w
    s[b + F_OUT] = y
    return y


@njit
def lowpass_reset(s, b, value):
    """:meth:`LowPass.reset` on the low-pass packed at ``s[b:]``."""
    s[b + L_OUT] = value


@njit
def lowpass_step(s, b, u):
    """:meth:`LowPass.step` on the low-pass packed at ``s[b:]``."""
    y = s[b + L_A] * s[b + L_OUT] + s[b + L_B] * u
    s[b + L_OUT] = y
    return y


# the classes call the plain-Python bodies (a compiled kernel called from Python pays for its
# dispatch on every call; only clamp, inside pid_reset, is still dispatched)
_pid_reset, _pid_step = py_func(pid_reset), py_func(pid_step)
_filter_reset, _filter_step = py_func(filter_reset), py_func(filter_step)
_lowpass_reset, _lowpass_step = py_func(lowpass_reset), py_func(lowpass_step)


def _slot(index: int, doc: str):
    """A float attribute stored in the block's packed ``state`` at ``index``."""

    def get(self):
        return float(self.state[index])

    def set_(self, value):
        self.state[index] = value

    return property(get, set_, doc=doc)


def _check_dt(dt: float) -> float:
    dt = float(dt)
    if not (dt > 0.0 and math.isfinite(dt)):
        raise ValueError(f"time step dt must be finite and > 0, got {dt!r}")
    return dt


def _check_time_constant(name: str, value: float) -> float:
    value = float(value)
    if not (value >= 0.0 and math.isfinite(value)):
        raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
    return value


@functools.lru_cache(maxsize=64)
def _zoh(a_cont, dt, xs):
    """``Ad = expm(A dt)`` and ``Bd = (I - Ad) x_ss`` of a 2-state filter, as float tuples
    (computed once per filter design: every run builds the same four filters).

    ``A`` is lower triangular here, ``[[a, 0], [c, b]]``, whose exponential has the closed
    form ``[[e^(a h), 0], [c (e^(a h) - e^(b h)) / (a - b), e^(b h)]]`` (``c h e^(a h)`` when
    ``a = b``); the off-diagonal term is written with ``expm1`` so that it stays accurate as
    ``a -> b``. (scipy's ``expm`` gives the same to rounding, but importing ``scipy.linalg``
    costs a whole ``mjroll run`` ~0.1 s.)
    """
    (a, a12), (c, b) = a_cont
    if a12 != 0.0:
        raise ValueError("_zoh: the filter matrix must be lower triangular")
    h = float(dt)
    ea, eb = math.exp(a * h), math.exp(b * h)
    d = a - b
    # (e^(a h) - e^(b h)) / (a - b) = e^(b h) expm1(d h) / d  ->  h e^(b h) as d -> 0
    phi = eb * (math.expm1(d * h) / d if d != 0.0 else h)
    ad = ((ea, 0.0), (c * phi, eb))
    bd = ((1.0 - ad[0][0]) * xs[0] - ad[0][1] * xs[1],
          -ad[1][0] * xs[0] + (1.0 - ad[1][1]) * xs[1])   # = int_0^dt expm(A s) ds B, exactly
    return ad, bd


def delay_samples(tau: float, dt: float) -> int:
    """Number of samples of a delay line for a delay ``tau`` [s] at step ``dt`` [s].

    ``floor(tau/dt + 0.5)`` (nearest integer, halves up), with a relative tolerance of 1e-9
    on ``tau/dt`` so that binary rounding of the ratio (0.1/0.004 = 25.000000000000004,
    0.3/0.1 = 2.9999999999999996) does not move the result.

    Parameters
    ----------
    tau : float
        Delay [s], >= 0.
    dt : float
        Time step [s], > 0.

    Returns
    -------
    int
        Samples n >= 0; the simulated delay is ``n dt``.
    """
    ratio = _check_time_constant("delay tau_p", tau) / _check_dt(dt)
    return int(math.floor(ratio * (1.0 + 1e-9) + 0.5))


class BiodynamicFilter:
    """McRuer-Krendel pilot H_P(s) = exp(-tau_P s)(T_L s + 1)/((T_I s + 1)(T_N s + 1)).

    The delay is a ring buffer of ``delay_samples = floor(tau_p/dt + 0.5)`` samples (nearest
    integer, halves up; see :func:`delay_samples`); the rational part is the exact ZOH
    equivalent of a 2-state realisation (module docstring). DC gain 1.

    Parameters
    ----------
    dt : float
        Time step [s], > 0.
    tau_p : float
        Effective pilot time delay [s], >= 0 (typically 0.1-0.2 s). 0: no delay.
    t_lead : float
        Lead time constant T_L [s], >= 0 (typically 0.1-1 s).
    t_lag_i : float
        Lag time constant T_I [s], >= 0 (typically 0.5-5 s).
    t_lag_n : float
        Neuromuscular lag T_N [s], >= 0 (typically 0.1 s). T_I or T_N may be 0 (first-order
        filter); both 0 only with ``t_lead == 0`` (pure delay).

    Attributes
    ----------
    delay_samples : int
        Length n of the delay line [samples].
    delay : float
        Simulated delay ``n dt`` [s].
    output : float
        Last output returned by :meth:`step` (or set by :meth:`reset`).

    Raises
    ------
    ValueError
        On a non-positive dt, a negative or non-finite parameter, or an improper filter
        (``t_lead > 0`` with both lags zero).
    """

    __slots__ = ("dt", "tau_p", "t_lead", "t_lag_i", "t_lag_n", "delay_samples", "delay",
                 "state")

    output = _slot(F_OUT, "Last output.")

    def __init__(self, dt: float, tau_p: float, t_lead: float, t_lag_i: float, t_lag_n: float):
        self.dt = _check_dt(dt)
        self.tau_p = _check_time_constant("tau_p", tau_p)
        self.t_lead = _check_time_constant("t_lead", t_lead)
        self.t_lag_i = _check_time_constant("t_lag_i", t_lag_i)
        self.t_lag_n = _check_time_constant("t_lag_n", t_lag_n)
        n = delay_samples(self.tau_p, self.dt)
        self.delay_samples = n
        self.delay = n * self.dt
        st = self.state = np.zeros(FILTER_HEAD + n)
        st[F_N] = n

        t1, t2 = sorted((self.t_lag_i, self.t_lag_n))
        tl = self.t_lead
        if t1 > 0.0:            # lag then lead-lag: 2 states, no feedthrough
            a_cont = [[-1.0 / t1, 0.0], [1.0 / t2, -1.0 / t2]]
            c, d, xs = (tl / t2, 1.0 - tl / t2), 0.0, (1.0, 1.0)
        elif t2 > 0.0:          # one lag: (T_L s + 1)/(T_2 s + 1), 1 state used
            a_cont = [[-1.0 / t2, 0.0], [0.0, 0.0]]
            c, d, xs = (1.0 - tl / t2, 0.0), tl / t2, (1.0, 0.0)
        elif tl == 0.0:         # gain 1
            a_cont = [[0.0, 0.0], [0.0, 0.0]]
            c, d, xs = (0.0, 0.0), 1.0, (0.0, 0.0)
        else:
            raise ValueError("t_lead > 0 with t_lag_i = t_lag_n = 0: H_P(s) is improper")

        ad, bd = _zoh(tuple(map(tuple, a_cont)), self.dt, tuple(xs))
        st[F_A11], st[F_A12] = ad[0]
        st[F_A21], st[F_A22] = ad[1]
        st[F_B1], st[F_B2] = bd
        st[F_C1], st[F_C2] = float(c[0]), float(c[1])
        st[F_D] = float(d)
        st[F_XS1], st[F_XS2] = xs
        self.reset(0.0)

    def reset(self, value: float = 0.0) -> None:
        """Steady state for the constant input ``value``.

        The delay line is filled with ``value``, the states are at their equilibrium and the
        output is ``value``; stepping with ``value`` then keeps the output at ``value``.

        Parameters
        ----------
        value : float
            Constant input (and output).
        """
        _filter_reset(self.state, 0, float(value))

    def step(self, u: float) -> float:
        """Advance by one time step with input ``u`` held over the step.

        Parameters
        ----------
        u : float
            Filter input (e.g. a tracking error or a desired control displacement).

        Returns
        -------
        float
            Output at the end of the step. After a step from a zero steady state, the first
            ``delay_samples`` outputs are exactly 0.
        """
        return float(_filter_step(self.state, 0, u))


class LowPass:
    """First-order lag ``T y' = u - y``, exact ZOH: ``y <- a y + (1 - a) u``, a = exp(-dt/T).

    Parameters
    ----------
    dt : float
        Time step [s], > 0.
    time_constant : float
        T [s], >= 0. 0 passes the input through.

    Attributes
    ----------
    output : float
        Last output.
    """

    __slots__ = ("dt", "time_constant", "state")

    output = _slot(L_OUT, "Last output.")

    def __init__(self, dt: float, time_constant: float):
        self.dt = _check_dt(dt)
        self.time_constant = _check_time_constant("time_constant", time_constant)
        st = self.state = np.zeros(LOWPASS_SIZE)
        st[L_A] = math.exp(-self.dt / self.time_constant) if self.time_constant > 0.0 else 0.0
        st[L_B] = 1.0 - st[L_A]

    def reset(self, value: float = 0.0) -> None:
        """Set the output (steady state for the constant input ``value``).

        Parameters
        ----------
        value : float
            Output.
        """
        _lowpass_reset(self.state, 0, float(value))

    def step(self, u: float) -> float:
        """Advance one step with ``u`` held; return the output at the end of the step.

        Parameters
        ----------
        u : float
            Input.

        Returns
        -------
        float
            New output.
        """
        return float(_lowpass_step(self.state, 0, u))


class RateLimiter:
    """Output follows the input but moves at most ``rate * dt`` per step.

    Parameters
    ----------
    dt : float
        Time step [s], > 0.
    rate : float
        Maximum rate of change [unit/s], > 0. ``math.inf`` passes the input through.

    Attributes
    ----------
    output : float
        Last output.
    """

    __slots__ = ("dt", "rate", "output", "_max_step")

    def __init__(self, dt: float, rate: float):
        self.dt = _check_dt(dt)
        rate = float(rate)
        if not rate > 0.0:
            raise ValueError(f"rate must be > 0 (math.inf for no limit), got {rate!r}")
        self.rate = rate
        self._max_step = rate * self.dt
        self.output = 0.0

    def reset(self, value: float = 0.0) -> None:
        """Set the output.

        Parameters
        ----------
        value : float
            Output.
        """
        self.output = float(value)

    def step(self, u: float) -> float:
        """Move the output toward ``u`` by at most ``rate * dt``.

        Parameters
        ----------
        u : float
            Target.

        Returns
        -------
        float
            New output.
        """
        y = self.output
        m = self._max_step
        if u - y > m:
            y += m
        elif y - u > m:
            y -= m
        else:
            y = u
        self.output = y
        return y


class PID:
    """Parallel PID with derivative on the measurement, conditional integration, saturation.

    Parameters
    ----------
    dt : float
        Time step [s], > 0.
    kp, ki, kd : float
        Proportional [out/err], integral [out/(err s)] and derivative [out s/err] gains. They
        may be changed between steps through the attributes of the same names.
    out_min, out_max : float
        Output limits, ``out_min <= out_max`` (infinite allowed).
    derivative_time_constant : float, optional
        T_f [s] of the derivative filter ``kd s/(T_f s + 1)`` used on the error when no
        measured rate is passed to :meth:`step`; default 0.05 s, 0 gives a backward
        difference.
    integrator_limit : float or None, optional
        The integral term (output units) is kept in ``[-integrator_limit, integrator_limit]``;
        None (default) keeps it in ``[out_min, out_max]``.

    Attributes
    ----------
    gain_scale : float
        Global multiplier of kp, ki and kd (default 1.0).
    integrator : float
        Integral term I [output units], gains included.
    output : float
        Last (saturated) output.
    saturated : bool
        Whether the last unsaturated output was at or beyond a limit.
    """

    __slots__ = ("dt", "derivative_time_constant", "integrator_limit", "state")

    kp = _slot(P_KP, "Proportional gain [out/err].")
    ki = _slot(P_KI, "Integral gain [out/(err s)].")
    kd = _slot(P_KD, "Derivative gain [out s/err].")
    gain_scale = _slot(P_GS, "Global multiplier of kp, ki and kd [-].")
    out_min = _slot(P_OMIN, "Lower output limit.")
    out_max = _slot(P_OMAX, "Upper output limit.")
    integrator = _slot(P_I, "Integral term [output units], gains included.")
    output = _slot(P_OUT, "Last (saturated) output.")
    saturated = property(lambda self: bool(self.state[P_SAT]),
                         doc="Whether the last unsaturated output was at or beyond a limit.")

    def __init__(self, dt: float, kp: float, ki: float, kd: float, out_min: float,
                 out_max: float, derivative_time_constant: float = 0.05,
                 integrator_limit: float | None = None):
        self.dt = _check_dt(dt)
        st = self.state = np.zeros(PID_SIZE)
        st[P_KP], st[P_KI], st[P_KD] = float(kp), float(ki), float(kd)
        st[P_GS] = 1.0
        out_min, out_max = float(out_min), float(out_max)
        if not out_min <= out_max:
            raise ValueError(f"need out_min <= out_max, got {out_min!r}, {out_max!r}")
        st[P_OMIN], st[P_OMAX] = out_min, out_max
        tf = _check_time_constant("derivative_time_constant", derivative_time_constant)
        self.derivative_time_constant = tf
        st[P_A] = math.exp(-self.dt / tf) if tf > 0.0 else 0.0
        st[P_B] = 1.0 - st[P_A]
        st[P_DT], st[P_INVDT] = self.dt, 1.0 / self.dt
        if integrator_limit is None:
            st[P_ILO], st[P_IHI] = out_min, out_max
        else:
            limit = float(integrator_limit)
            if not limit >= 0.0:
                raise ValueError(f"integrator_limit must be >= 0 or None, got {limit!r}")
            st[P_ILO], st[P_IHI] = -limit, limit
        self.integrator_limit = integrator_limit
        self.reset(0.0)

    def reset(self, output: float = 0.0, error: float = 0.0, measurement_rate: float = 0.0) -> None:
        """Bumpless start: preload the integrator so the next output is ``output``.

        The integrator is set to ``output - g kp error + g kd measurement_rate`` (clamped to
        its limits) and the derivative filter to rest at ``error``, so the first
        :meth:`step` with this ``error`` (and this ``measurement_rate``, if one is passed)
        returns ``output`` (if within the output limits and the integrator limits).

        Parameters
        ----------
        output : float
            Output to start from.
        error : float, optional
            Error expected at the first step (default 0).
        measurement_rate : float, optional
            Measured rate expected at the first step (default 0). Leave it 0 if the steps
            will use the filtered derivative of the error (that derivative starts at 0).
        """
        _pid_reset(self.state, 0, float(output), float(error), float(measurement_rate))

    def step(self, error: float, measurement_rate: float | None = None) -> float:
        """One control step.

        Parameters
        ----------
        error : float
            Reference minus measurement, held over the step.
        measurement_rate : float or None, optional
            Measured time derivative of the controlled variable. If given, the derivative
            term is ``-gain_scale * kd * measurement_rate``; if None, the filtered derivative
            of the error.

        Returns
        -------
        float
            Output, saturated to ``[out_min, out_max]``.
        """
        if measurement_rate is None:
            return float(_pid_step(self.state, 0, error, False, 0.0))
        return float(_pid_step(self.state, 0, error, True, measurement_rate))


class GainSchedule:
    """Gain multiplier interpolated linearly in a scalar (wheel height) between two points.

    ``k(h) = k0`` for ``h <= h0``, ``k1`` for ``h >= h1``, linear in between.

    Parameters
    ----------
    h0, h1 : float
        Ends of the ramp [m], ``h0 < h1``.
    k0, k1 : float
        Values at and beyond the ends.

    Attributes
    ----------
    output : float
        Last value returned by :meth:`step` or a call.
    """

    __slots__ = ("h0", "h1", "k0", "k1", "output", "_slope")

    def __init__(self, h0: float, h1: float, k0: float, k1: float):
        h0, h1 = float(h0), float(h1)
        if not h0 < h1:
            raise ValueError(f"need h0 < h1, got {h0!r}, {h1!r}")
        self.h0, self.h1, self.k0, self.k1 = h0, h1, float(k0), float(k1)
        self._slope = (self.k1 - self.k0) / (h1 - h0)
        self.output = self.k0

    def __call__(self, h: float) -> float:
        """Value at ``h``.

        Parameters
        ----------
        h : float
            Scheduling variable (wheel height [m]).

        Returns
        -------
        float
            Interpolated gain multiplier.
        """
        if h <= self.h0:
            k = self.k0
        elif h >= self.h1:
            k = self.k1
        else:
            k = self.k0 + self._slope * (h - self.h0)
        self.output = k
        return k

    def step(self, u: float) -> float:
        """Same as calling the schedule with ``u`` (stateless; for a uniform block interface).

        Parameters
        ----------
        u : float
            Scheduling variable.

        Returns
        -------
        float
            Interpolated gain multiplier.
        """
        return self(u)

    def reset(self, value: float = 0.0) -> None:
        """Set ``output`` to the value at ``value`` (the schedule has no state).

        Parameters
        ----------
        value : float
            Scheduling variable.
        """
        self(value)
