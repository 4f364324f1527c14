"""Optional numba compilation for the scalar force kernels.

Force-model kernels are written as plain functions of floats (``math`` only, no per-call
allocation) so that they run as ordinary Python and compile unchanged with numba's nopython
mode. ``njit`` compiles when numba is importable and ``MJROLL_NO_JIT`` is unset; otherwise it
returns the function untouched, which is the reference implementation the tests compare with.
With ``MJROLL_NO_JIT=1`` the whole takeoff loop is plain Python too, the paper pilot runs its
kernels' Python bodies, and MuJoCo is stepped with ``mujoco.mj_step`` (:mod:`mjroll.mjstep`).
The flag is read once, at import.

numba's cache and edits in other files
--------------------------------------
``cache=True`` keys a kernel's machine code on its own file only: a kernel that calls a
kernel of another file, or reads an index constant declared in :mod:`mjroll.layout`, kept its
stale machine code after that other file changed (a silent wrong answer after an edit). So
every kernel's cache entry is stamped with the SHA-256 of every source file that holds or
feeds a kernel (:func:`kernel_sources`), and kept where :mod:`mjroll.kernel_cache` says: the
cache the wheel build compiled (shipped in the package) or a per-user folder of this source
state. ``NUMBA_CACHE_DIR``, when the user sets it, is used as it is (numba's own keys).
"""

import os

from mjroll.kernel_cache import KERNEL_FEEDS, kernel_source_hash, kernel_sources

__all__ = ["JIT_ENABLED", "KERNEL_FEEDS", "kernel_sources", "kernel_source_hash", "njit",
           "cfunc", "py_func"]

JIT_ENABLED = False

if not os.environ.get("MJROLL_NO_JIT"):
    try:  # pragma: no cover - depends on the environment
        import numba as _numba

        JIT_ENABLED = True
    except ImportError:  # pragma: no cover
        _numba = None
    if JIT_ENABLED:  # pragma: no cover - depends on the environment
        from mjroll import kernel_cache as _kernel_cache

        _kernel_cache.install()


def njit(func=None, **options):
    """Compile ``func`` with ``numba.njit(cache=True)`` when available, else return it as is."""

    def wrap(f):
        if not JIT_ENABLED:
            return f
        opts = {"cache": True, "nogil": True}
        opts.update(options)
        return _numba.njit(**opts)(f)

    if func is None:
        return wrap
    return wrap(func)


if JIT_ENABLED:  # pragma: no cover - depends on the environment
    from numba import carray, types as _types

    PILOT_SIGNATURE = _types.void(
        _types.CPointer(_types.float64), _types.int64, _types.CPointer(_types.float64),
        _types.int64, _types.CPointer(_types.float64), _types.CPointer(_types.float64),
        _types.CPointer(_types.float64))
    """C signature of a compiled pilot's ``reset`` and ``step`` (mjroll.loop)::

        void f(double *params, int64 n_params, double *state, int64 n_state,
               double *obs, double *cmd, double *ctl)
    """
else:
    PILOT_SIGNATURE = None

    def carray(ptr, shape):
        """Without numba a compiled pilot is called with arrays, never pointers."""
        return ptr


def cfunc(signature, **options):
    """``numba.cfunc(signature, cache=True)`` when compiling, else the function as is (it is
    then called directly, never through its address)."""

    def wrap(f):
        if not JIT_ENABLED:
            return f
        opts = {"cache": True, "nopython": True}
        opts.update(options)
        return _numba.cfunc(signature, **opts)(f)

    return wrap


def py_func(f):
    """The plain-Python body of a compiled kernel (``f`` itself without numba).

    For the calls Python makes once or a few times per run (set-up, a reset, one
    observation): each compiled kernel first called from Python loads its machine code from
    numba's cache, ~20 ms apiece, which a whole ``mjroll run`` would pay for a dozen kernels
    it calls once. Inside the compiled loop the same kernels are compiled as usual."""
    return getattr(f, "py_func", f)
