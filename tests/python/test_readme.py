"""The README's Python quick start, run as it is written (so that it cannot rot)."""
import os
import re
import subprocess
import sys

import pytest

from conftest import ROOT

MARKER = "<!-- python-quick-start:"


def quick_start_block():
    """The first ```sh block after the marker comment in README.md."""
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    at = text.index(MARKER)
    m = re.compile(r"```sh\n(.*?)\n```", re.S).search(text, at)
    assert m, "no ```sh block after the quick start marker"
    return m.group(1)


@pytest.mark.skipif("TAUT_BUILD_DIR" not in os.environ, reason="needs the build folder (run through ctest)")
def test_the_readme_quick_start_runs(tmp_path):
    block = quick_start_block()
    assert "taut.Runner" in block and "taut.validate" in block and ".yaml" in block  # the parts it shows
    # A folder laid out as the repository after the quick start: maps/ and build/ (this build),
    # python3 the interpreter the build found; the block's outputs land here.
    os.symlink(os.path.join(ROOT, "maps"), tmp_path / "maps")
    os.symlink(os.environ["TAUT_BUILD_DIR"], tmp_path / "build")
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    os.symlink(sys.executable, bin_dir / "python3")
    env = dict(os.environ, PATH=str(bin_dir) + os.pathsep + os.environ.get("PATH", ""))
    env.pop("PYTHONPATH", None)  # the block sets its own
    r = subprocess.run(["bash", "-e", "-o", "pipefail", "-c", block], cwd=str(tmp_path), env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    out = r.stdout
    assert re.search(r"^True [\d.]+ [\d.]+ \(\d+, 100, 2\)", out, re.M), out  # solved, length, bound, raw
    assert re.search(r"^True$", out, re.M), out                                 # validated
    m = re.search(r"^(\d+) \(50, 2\) True$", out, re.M)                         # the lifelong loop
    assert m and int(m.group(1)) > 0, out
    assert re.search(r"^True \{'resolution': 0\.08, 'origin': \(-8\.0, -7\.52\), 'units': 'cells'\}$", out, re.M), out
    for f in ("plan.json", "plan.svg", "geb.yaml", "geb_plan.json"):
        assert (tmp_path / f).exists()
