"""MuJoCo's ``mj_step`` for the compiled loop: found once, checked once, with a Python fallback.

The compiled takeoff loop (:mod:`mjroll.loop`) steps the model through one call,
:func:`mj_step_call` ``(fn, model, data)``: three integers from :func:`handles`. Everything
the loop knows of how MuJoCo is reached is in this module.

The two ways to step
--------------------
``c`` (the fast path)
    The compiled loop calls the C function ``void mj_step(const mjModel*, mjData*)`` of
    libmujoco at its address, with the addresses of the model's and the data's C structs.
    None of this is public API of MuJoCo's Python bindings: the library is found in the
    ``mujoco`` package's folder (``libmujoco.so*``, ``libmujoco*.dylib``, ``mujoco.dll``) and
    must report the bindings' version (``mj_versionString``); the structs' addresses are the
    bindings' private ``_address`` attributes. So before the first use a probe model (a free
    body falling on a plane) is stepped both ways, through the address and with
    ``mujoco.mj_step``, and must give the same state bit for bit.
``python`` (the fallback)
    ``mujoco.mj_step(model, data)``, the bindings' public function, called from Python: the
    model and data are registered under keys (weakly, by ``id``) and looked up per step.
    With numba the compiled loop still calls an address, that of a ctypes callback into
    Python, so the loop's machine code (and numba's cache of it) is the same in both ways;
    the callback costs a few microseconds per step. Without numba (``MJROLL_NO_JIT=1``) the
    loop is plain Python and calls it directly, with no ctypes at all.

How the way is chosen
---------------------
The environment variable ``MJROLL_MJSTEP`` (:data:`MODE_ENV`), read at the first use:

``auto`` (default, also when unset or empty)
    ``c`` when the library, its version, the ``_address`` attributes and the probe all pass;
    otherwise ``python``, with one warning line naming the MuJoCo version, what failed, the
    tested range (:data:`TESTED`) and this variable.
``c``
    The fast path or nothing: a failed lookup raises :class:`MjStepError` (one line, the
    same facts).
``python``
    The fallback, with no lookup (and no warning).

``MJROLL_NO_JIT=1`` always steps the ``python`` way (a plain-Python loop has no use for an
address). Either way the takeoff is the same: both call the same C ``mj_step`` on the same
structs (``tests/unit/test_mjstep.py``; the paper case is flown both ways in
``tests/regression/test_no_jit.py``).

Layer 5 (with the vehicle): the first module of the loop that imports ``mujoco``.
"""

from __future__ import annotations

import ctypes
import functools
import glob
import logging
import os
import weakref
from typing import NamedTuple

import mujoco

from mjroll._jit import JIT_ENABLED, njit
from mjroll.errors import InputDataError

__all__ = ["MODE_ENV", "TIMERS_ENV", "TESTED", "MjStepError", "Stepper", "stepper", "handles",
           "quiet_timers",
           "mj_step_call", "python_step"]

MODE_ENV = "MJROLL_MJSTEP"
MODES = ("auto", "c", "python")
TESTED = ">=4.0,<4.3"
"""The MuJoCo versions mjroll is tested with (4.0.0, 4.0.1, 4.1.0, 4.2.0): ``pyproject.toml``'s
requirement (``tests/unit/test_mjstep.py`` checks that the two agree)."""


class MjStepError(InputDataError):
    """The fast path was demanded (``MJROLL_MJSTEP=c``) and cannot be had, or the variable
    has a value that is not a mode; one line (an input error: the CLI prints it, exit 2)."""


class Stepper(NamedTuple):
    """How the loop steps: ``mode`` (``"c"`` or ``"python"``), ``address`` (of the C
    ``mj_step``, or of the Python callback; 0 without numba) and ``reason`` (why the fallback
    was taken; empty on the fast path)."""

    mode: str
    address: int
    reason: str


# ------------------------------------------------------------------ the python way
_OBJECTS: weakref.WeakValueDictionary = weakref.WeakValueDictionary()
"""Models and data stepped the python way, by ``id`` (weakly: a run's vehicle owns them)."""


def python_step(model_key, data_key) -> None:
    """``mujoco.mj_step`` on the model and data registered under these keys (by
    :func:`handles`)."""
    mujoco.mj_step(_OBJECTS[int(model_key)], _OBJECTS[int(data_key)])


_LOG = logging.getLogger(__name__)
_C_FUNCTION: list = []


def _callback(model_key, data_key):
    # called from compiled code: an exception cannot go up through it, so the state is made
    # non-finite (the loop then ends the run as diverged) and the error is told as a warning
    try:
        python_step(model_key, data_key)
    except BaseException as exc:  # noqa: BLE001 - nothing may escape a C callback
        data = _OBJECTS.get(int(data_key or 0))
        if data is not None:
            data.qpos[:] = float("nan")
        _LOG.warning("mjroll: mujoco.mj_step failed: %s: %s", type(exc).__name__, exc)


_CALLBACK = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_void_p)(_callback)
_CALLBACK_ADDRESS = ctypes.cast(_CALLBACK, ctypes.c_void_p).value


# ------------------------------------------------------------------ the c way
def _library():
    """libmujoco's ``mj_step`` as a ctypes function, checked to be the bindings' version."""
    here = os.path.dirname(mujoco.__file__)
    found = sorted(glob.glob(os.path.join(here, "libmujoco.so*"))
                   + glob.glob(os.path.join(here, "libmujoco*.dylib"))
                   + glob.glob(os.path.join(here, "mujoco.dll")))
    found = [f for f in found if "filament" not in os.path.basename(f)]
    if not found:
        raise LookupError(f"no libmujoco in {here}")
    lib = ctypes.CDLL(found[0])
    lib.mj_versionString.restype = ctypes.c_char_p
    version = lib.mj_versionString().decode()
    if version != mujoco.mj_versionString():
        raise LookupError(f"{os.path.basename(found[0])} is MuJoCo {version}, the bindings "
                          f"are {mujoco.mj_versionString()}")
    fn = lib.mj_step
    fn.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
    fn.restype = None
    return fn


_PROBE_XML = """<mujoco><option timestep="0.002"/><worldbody><geom type="plane" size="1 1 .1"/>
<body pos="0 0 .2" euler="10 20 30"><freejoint/><geom type="box" size=".05 .04 .03"/></body>
</worldbody></mujoco>"""


def struct_address(obj) -> int:
    """The address of the C struct behind an ``MjModel`` or ``MjData`` (the bindings' private
    ``_address``); ``LookupError`` when it is missing or not an address."""
    address = getattr(obj, "_address", None)
    if isinstance(address, bool) or not isinstance(address, int) or address <= 0:
        raise LookupError(f"{type(obj).__name__}._address is {address!r}, not an address")
    return address


def _probe(fn) -> None:
    """Step a probe model 50 times through ``fn`` and with ``mujoco.mj_step``: the same."""
    model = mujoco.MjModel.from_xml_string(_PROBE_XML)
    a, b = mujoco.MjData(model), mujoco.MjData(model)
    for _ in range(50):
        fn(struct_address(model), struct_address(a))
        mujoco.mj_step(model, b)
    if not (a.time == b.time and (a.qpos == b.qpos).all() and (a.qvel == b.qvel).all()):
        raise LookupError("mj_step through the address does not step as mujoco.mj_step")


def _mode_asked() -> str:
    if not JIT_ENABLED:
        return "python"
    asked = os.environ.get(MODE_ENV, "").strip().lower() or "auto"
    if asked not in MODES:
        raise MjStepError(f"{MODE_ENV}={asked!r}: allowed: {', '.join(MODES)}")
    return asked


@functools.lru_cache(maxsize=1)
def stepper() -> Stepper:
    """The way the loop steps in this process (module docstring), decided at the first call."""
    asked = _mode_asked()
    if asked == "python":
        return Stepper("python", _CALLBACK_ADDRESS if JIT_ENABLED else 0, f"{MODE_ENV} or "
                       "MJROLL_NO_JIT asked for it")
    try:
        fn = _library()
        _probe(fn)
    except Exception as exc:  # noqa: BLE001 - any failure of the private lookups
        why = (f"MuJoCo {mujoco.__version__}: the compiled loop cannot call mj_step directly "
               f"({type(exc).__name__}: {exc}); mjroll is tested with mujoco{TESTED}")
        if asked == "c":
            raise MjStepError(f"{why}; unset {MODE_ENV} (or set {MODE_ENV}=python) to step "
                              "with mujoco.mj_step from Python") from None
        _LOG.warning("mjroll: warning: %s; stepping with mujoco.mj_step from Python instead "
                     "(set %s=python to choose this and silence the warning)", why, MODE_ENV)
        return Stepper("python", _CALLBACK_ADDRESS, why)
    _C_FUNCTION.append(fn)   # the ctypes function must stay alive: the loop calls its address
    return Stepper("c", ctypes.cast(fn, ctypes.c_void_p).value, "")


# ------------------------------------------------------------------ MuJoCo's timers
TIMERS_ENV = "MJROLL_MUJOCO_TIMERS"
"""Set (to anything) to keep MuJoCo's own timers (``mjData.timer``) running."""

_TIME_CALLBACK: list = []


def _zero_time() -> float:
    return 0.0


@functools.lru_cache(maxsize=1)
def quiet_timers() -> bool:
    """Point MuJoCo's time callback (``mjcb_time``) at a C function that returns 0.

    ``mj_step`` reads its clock about ten times per step for ``mjData.timer``, which nothing
    in mjroll reads: that cost 1.1 us of a 7.6-us ``mj_step`` of the Apache model (a run's
    MuJoCo state is bit-identical either way: ``tests/unit/test_mjstep.py``). Done once per
    process, when the first run gets its handles; not when :data:`TIMERS_ENV` is set, when
    another callback is already installed, or without numba (a C function is needed: a
    Python callback would cost more than the clock). Returns whether it was done."""
    if not JIT_ENABLED or os.environ.get(TIMERS_ENV) or mujoco.get_mjcb_time() is not None:
        return False
    from numba import types as _types

    from mjroll._jit import cfunc

    zero = cfunc(_types.float64())(_zero_time)
    pointer = ctypes.CFUNCTYPE(ctypes.c_double)(zero.address)
    _TIME_CALLBACK.extend((zero, pointer))   # both must stay alive while MuJoCo calls it
    mujoco.set_mjcb_time(pointer)
    return True


def handles(model, data) -> tuple[int, int, int]:
    """``(fn, model, data)`` for :func:`mj_step_call`: the addresses of the C ``mj_step``
    and of the structs (fast path), or the callback's address and the keys under which the
    model and data are registered (fallback). Quiets MuJoCo's timers (:func:`quiet_timers`)."""
    quiet_timers()
    way = stepper()
    if way.mode == "c":
        return way.address, struct_address(model), struct_address(data)
    _OBJECTS[id(model)], _OBJECTS[id(data)] = model, data
    return way.address, id(model), id(data)


# ------------------------------------------------------------------ the call
if JIT_ENABLED:  # pragma: no cover - depends on the environment
    from llvmlite import ir
    from numba import types as _types
    from numba.extending import intrinsic

    @intrinsic
    def _call_void2(typingctx, fn, a, b):
        """Call ``void fn(void*, void*)`` at an address (all three given as integers)."""
        sig = _types.void(fn, a, b)

        def codegen(context, builder, signature, args):
            ptr = ir.IntType(8).as_pointer()
            fnty = ir.FunctionType(ir.VoidType(), [ptr, ptr])
            f = builder.inttoptr(args[0], fnty.as_pointer())
            builder.call(f, [builder.inttoptr(args[1], ptr), builder.inttoptr(args[2], ptr)])
            return context.get_dummy_value()

        return sig, codegen

    @njit
    def mj_step_call(fn, model, data):
        """One ``mj_step``: ``void fn(model, data)`` at the address ``fn`` (from
        :func:`handles`)."""
        _call_void2(fn, model, data)

else:
    def mj_step_call(fn, model, data):
        """One ``mj_step`` without numba: ``mujoco.mj_step`` on the registered objects."""
        python_step(model, data)
