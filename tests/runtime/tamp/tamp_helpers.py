"""Shared helpers of the TAMP loop's tests (put on sys.path by conftest.py)."""

import hashlib
import os
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
SPECS = ROOT / "specs"


def compile_spec(spec: Path, out_root: Path) -> Path:
    """``specc compile`` of ``spec`` into ``out_root/<stem>`` (strategies and world.json)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    r = subprocess.run(
        [sys.executable, "-m", "specc", "compile", str(spec), "-o", str(out_root)],
        capture_output=True,
        text=True,
        env=env,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    return out_root / spec.stem


def cached(stem: str) -> Path:
    """The artifacts of ``specs/<stem>.spec``, compiled once per spec version into the cache
    (``$SPECC_CACHE`` or ``~/.cache/specc``)."""
    spec = SPECS / f"{stem}.spec"
    sha = hashlib.sha256(spec.read_bytes()).hexdigest()[:16]
    base = Path(os.environ.get("SPECC_CACHE") or Path.home() / ".cache" / "specc")
    root = base / "tamp" / f"{stem}-{sha}"
    if not (root / stem / "world.json").is_file():
        tmp = root.with_name(root.name + f".tmp{os.getpid()}")
        shutil.rmtree(tmp, ignore_errors=True)
        compile_spec(spec, tmp)
        shutil.rmtree(root, ignore_errors=True)
        os.replace(tmp, root)
    return root / stem


def copy_folder(src: Path, dst: Path) -> Path:
    shutil.copytree(src, dst)
    return dst
