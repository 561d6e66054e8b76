"""What the Python module's tests share: the quatray program built beside the module, the
source tree's scenes, and running the program the way a user would."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("QUATRAY_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("QUATRAY_BINARY", str(SOURCE / "build/release/src/quatray"))


def scene_path(name):
    return str(SOURCE / "scenes" / name)


def run_cli(*args, check=True):
    """Runs quatray with `args`; returns the completed process (text output)."""
    done = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"quatray {' '.join(map(str, args))} exited {done.returncode}:\n"
                             f"{done.stderr}")
    return done


@pytest.fixture
def cli():
    return run_cli
