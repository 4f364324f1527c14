"""Shared fixtures. Tests run against the installed package or the source tree alike."""

import os

# Never open a window or need a display in tests.
os.environ.setdefault("MUJOCO_GL", "egl")
