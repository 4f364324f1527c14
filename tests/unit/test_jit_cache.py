"""numba's cache folder follows every file a kernel depends on (mjroll._jit).

numba keys cached machine code on the kernel's own file only; an edit to mjroll/layout.py
(the index constants), controllers/blocks.py (kernels the paper kernel calls) or
mjroll/rotor_algebra.py (generated algebra) left stale machine code in use. The cache folder
is therefore named by a hash over those files.
"""

import os
import subprocess
import sys
from pathlib import Path

import mjroll
from mjroll import _jit, kernel_cache

PACKAGE = Path(mjroll.__file__).resolve().parent


def test_the_files_whose_edits_were_missed_are_hashed():
    names = {p.name for p in _jit.kernel_sources()}
    for name in ("layout.py", "rotor_algebra.py", "blocks.py", "paper_kernel.py", "loop.py",
                 "rotor.py", "history.py"):
        assert name in names, name


def test_an_edit_to_any_source_changes_the_folder(tmp_path, monkeypatch):
    files = [tmp_path / "layout.py", tmp_path / "loop.py"]
    for f in files:
        f.write_text("X = 1\n")
    monkeypatch.setattr(kernel_cache, "kernel_sources", lambda: files)
    first = _jit.kernel_source_hash()
    files[0].write_text("X = 2\n")          # an index constant changes
    assert _jit.kernel_source_hash() != first
    files[0].write_text("X = 1\n")
    assert _jit.kernel_source_hash() == first


def test_a_process_compiles_into_the_folder_of_its_sources(tmp_path):
    """Without a shipped cache of this source state, a process's kernels go to the per-user
    folder named by the source hash; NUMBA_CACHE_DIR, when set, is numba's own business."""
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "MJROLL_NO_JIT")}
    env["HOME"] = str(tmp_path)
    probe = ("import mjroll._jit as j, mjroll.kernel_cache as k; "
             "print(k.folder(), j.JIT_ENABLED, k.shipped_dir().is_dir())")
    out = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True,
                         text=True, check=True).stdout.split()
    if out[1] == "True" and out[2] == "False":
        assert Path(out[0]) == tmp_path / ".cache" / "mjroll" / "numba" / _jit.kernel_source_hash()
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "mine")
    out = subprocess.run([sys.executable, "-c", probe], env=env, capture_output=True,
                         text=True, check=True).stdout.split()
    assert out[0] == "None"   # the user's choice is kept: numba's own locators
