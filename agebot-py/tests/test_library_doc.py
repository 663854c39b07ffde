"""docs/library.md's Python quick start runs as written (from the repository's root)."""

import os
import re

from conftest import ROOT


def test_python_quick_start_runs(capsys):
    page = (ROOT / "docs" / "library.md").read_text()
    python = page[page.index("## Python") :]
    blocks = re.findall(r"```python\n(.*?)```", python, re.S)
    assert len(blocks) == 1
    os.chdir(ROOT)
    exec(compile(blocks[0], "docs/library.md", "exec"), {})
    out = capsys.readouterr().out
    assert "['arm', 'wrist']" in out
    assert "--q has 2 values, the part has 4 joints" in out
