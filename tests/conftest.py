"""Shared fixtures. Tests run against the installed package or the source tree alike."""

import os

# Never open a window or need a display in tests.
os.environ.setdefault("MUJOCO_GL", "egl")

import pathlib
import signal

import pytest

if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    # A suite started in the background (nohup, or `&` without job control) inherits SIGINT
    # ignored, and so would every command the Ctrl-C tests start (an ignored signal stays
    # ignored across exec, and Python then installs no KeyboardInterrupt handler): give the
    # test process its default handler, so the commands it starts get theirs.
    signal.signal(signal.SIGINT, signal.default_int_handler)

FAST_TIERS = ("unit", "model")
"""Folders whose tests make the fast tier (``pytest -m "not slow"``), with every test marked
``fast`` elsewhere (the command smoke tests). Everything else (the scenario and regression
tiers: whole takeoffs, sweeps, charts, videos, subprocess command lines) is marked ``slow``
here, so a new test file lands in the tier of its folder without a marker to remember. A test
in a fast folder that flies whole takeoffs carries ``@pytest.mark.slow`` itself."""


def pytest_collection_modifyitems(config, items):
    for item in items:
        tier = pathlib.Path(str(item.fspath)).parent.name
        if tier not in FAST_TIERS and item.get_closest_marker("fast") is None:
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="session", autouse=True)
def kernels_ready():
    """The flight kernels compiled (or loaded) once, before the first test: a command run in
    a test then prints no first-compile notice (mjroll.kernel_warm.ensure_ready), whichever
    test comes first."""
    from mjroll.kernel_warm import ensure_ready

    ensure_ready()
