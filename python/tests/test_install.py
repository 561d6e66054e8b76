"""`cmake --install BUILD --prefix P` puts the package where Debian's python3 looks under
that prefix, and the installed copy imports and renders from elsewhere."""

import os
import subprocess
import sys

import pytest

from conftest import scene_path


def test_installed_package_renders(tmp_path):
    build, cmake = os.environ.get("QUATRAY_BUILD_DIR"), os.environ.get("CMAKE_COMMAND", "cmake")
    if not build:
        pytest.fail("QUATRAY_BUILD_DIR is not set (CTest sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = prefix / "lib" / version / "dist-packages"
    assert (site / "quatray" / "__init__.py").is_file()
    assert not (site / "quatray" / "__pycache__").exists()
    script = ("import quatray, sys; s = quatray.load(sys.argv[1]); "
              "print(quatray.__file__, s.render(width=32, height=18, samples=1).shape)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    done = subprocess.run([sys.executable, "-c", script, scene_path("hierarchy.yaml")],
                          cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith(str(site / "quatray" / "__init__.py"))
    assert done.stdout.strip().endswith("(18, 32, 4)")
