"""What every test of the Python module shares: the versor command built beside the module, to
compare against, the source tree's scenes, and small scenes written into the test's own folder."""
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("VERSOR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
VERSOR_CLI = os.environ.get("VERSOR_CLI", "versor")

# 180 degrees about +Y over one second, at 2 frames a second: frame 1 is t = 0.5 s. An arrow
# (along +X), so each of the three frames looks different.
HALF_TURN = """\
[output]
size = [64, 48]
fps = 2
frames = 3
samples = 1

[[object]]
name = "arrow"
mesh = "arrow"

[[object.keys]]
time = 0.0
axis = [0, 1, 0]
angle = 0

[[object.keys]]
time = 1.0
axis = [0, 1, 0]
angle = 180
"""


def run_cli(*args, check=True):
    """Runs the versor command; its stdout, stderr and exit status."""
    done = subprocess.run([VERSOR_CLI, *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError("versor %s exited %d: %s" % (" ".join(map(str, args)), done.returncode, done.stderr))
    return done


@pytest.fixture
def half_turn(tmp_path):
    path = tmp_path / "half_turn.toml"
    path.write_text(HALF_TURN)
    return path
