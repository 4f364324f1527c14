"""Wheel build hook: compile the flight kernels while the wheel is built, so that the first
``mjroll run`` after ``pip install .`` loads them instead of compiling for a minute.

The hook runs ``python -m mjroll.kernel_warm`` on the source tree, in the build environment
(the project's runtime dependencies are installed there: ``require-runtime-dependencies`` in
``pyproject.toml``), with ``MJROLL_KERNEL_CACHE_BUILD`` naming a temporary folder; the folder
goes into the wheel as ``mjroll/_kernel_cache``. numba's cache entries there are keyed on the
kernels' source hash and place, numba, Python and this machine's CPU
(:mod:`mjroll.kernel_cache`), so a wheel taken to another machine or numba simply compiles
once on first use, with a notice.

``MJROLL_SKIP_KERNEL_BUILD=1`` builds the wheel without it. A failed warm-up does not fail the
build (the kernels then compile on first use, announced); its output is shown.
Editable installs skip it (the source tree is the package: the per-user cache serves it).
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
import time

from hatchling.builders.hooks.plugin.interface import BuildHookInterface


class KernelCacheHook(BuildHookInterface):
    PLUGIN_NAME = "custom"

    def initialize(self, version, build_data):
        self._tmp = None
        if self.target_name != "wheel" or version == "editable":
            return
        if os.environ.get("MJROLL_SKIP_KERNEL_BUILD"):
            self.app.display_info("mjroll: MJROLL_SKIP_KERNEL_BUILD set: kernels not compiled")
            return
        self._tmp = tempfile.mkdtemp(prefix="mjroll_kernels_")
        env = {k: v for k, v in os.environ.items()
               if k not in ("NUMBA_CACHE_DIR", "MJROLL_NO_JIT", "NUMBA_DISABLE_JIT")}
        env["MJROLL_KERNEL_CACHE_BUILD"] = self._tmp
        env["PYTHONPATH"] = self.root + os.pathsep + env.get("PYTHONPATH", "")
        env.setdefault("OMP_NUM_THREADS", "1")
        env.setdefault("OPENBLAS_NUM_THREADS", "1")
        self.app.display_info("mjroll: compiling the flight kernels for the wheel "
                              "(about a minute of CPU, once per install) ...")
        t = time.perf_counter()
        proc = subprocess.run([sys.executable, "-m", "mjroll.kernel_warm"], cwd=self.root,
                              env=env, capture_output=True, text=True)
        if proc.returncode != 0:
            self.app.display_warning(
                "mjroll: compiling the kernels at build failed; they will compile on first "
                "use instead.\n" + (proc.stdout + proc.stderr)[-3000:])
            return
        self.app.display_info(f"mjroll: {proc.stderr.strip().splitlines()[-1]} "
                              f"({time.perf_counter() - t:.0f} s wall)")
        build_data["force_include"][self._tmp] = "mjroll/_kernel_cache"

    def finalize(self, version, build_data, artifact_path):
        if getattr(self, "_tmp", None):
            shutil.rmtree(self._tmp, ignore_errors=True)
