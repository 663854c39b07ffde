"""The example script runs and writes its figure (matplotlib is installed where it runs)."""

import os
import subprocess
import sys

import pytest

from conftest import ROOT


def test_plot_forces_writes_its_figure(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "forces.png"
    p = subprocess.run(
        [sys.executable, "agebot-py/examples/plot_forces.py", "--out", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert p.returncode == 0, p.stderr
    assert "400 samples" in p.stdout
    assert out.stat().st_size > 10000
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
