"""cmake --install puts the package in <prefix>/lib/python3.X/dist-packages/taut, and it plans from there."""
import os
import subprocess
import sys

import pytest

from conftest import ROOT


@pytest.mark.skipif("TAUT_BUILD_DIR" not in os.environ, reason="needs the build folder (run through ctest)")
def test_the_installed_package_finds_its_plugins_and_configs(tmp_path):
    prefix = tmp_path / "prefix"
    r = subprocess.run(["cmake", "--install", os.environ["TAUT_BUILD_DIR"], "--prefix", str(prefix)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    site = prefix / "lib" / ("python%d.%d" % sys.version_info[:2]) / "dist-packages"
    assert (site / "taut" / "__init__.py").exists()
    script = ("import taut, numpy as np\n"
              "assert taut.plugin_dir().startswith(%r)\n"
              "p = taut.plan(taut.Grid(np.zeros((3, 5), dtype=bool)), [[0, 0], [4, 2]], [[4, 0], [0, 2]])\n"
              "print(p.solved, taut.validate(p).ok)\n" % str(prefix))
    env = dict(os.environ, PYTHONPATH=str(site))
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env, cwd=str(tmp_path))
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["True", "True"]
