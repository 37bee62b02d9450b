"""The pytest plugin versor.pytest, run by Debian's pytest in a project of its own (a temporary folder
with a pytest.ini, scenes and tests), as a user's project runs it: `python3 -m pytest -p versor.pytest`.
Checked: pytest's exit status and what it prints for a passing, a failing, a missing-golden and an
updating run, the goldens written (the command's, byte for byte), and one report for the run."""
import os
import re
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

from conftest import HALF_TURN, run_cli

TESTS = '''\
def test_half_turn(versor_check):
    versor_check("scenes/half_turn.toml")


def test_quarter_turn(versor_check):
    versor_check("scenes/quarter_turn.toml", tolerances={"fail": 0.5})
'''


def run_pytest(project, *args):
    env = dict(os.environ, PYTHONDONTWRITEBYTECODE="1")
    return subprocess.run([sys.executable, "-m", "pytest", "-p", "versor.pytest", "-p", "no:cacheprovider", "-rA", *args],
                          cwd=project, capture_output=True, text=True, env=env)


@pytest.fixture
def project(tmp_path):
    (tmp_path / "pytest.ini").write_text("[pytest]\nversor_golden_root = goldens\nversor_backend = auto\n")
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "half_turn.toml").write_text(HALF_TURN)
    (tmp_path / "scenes" / "quarter_turn.toml").write_text(HALF_TURN.replace("angle = 180", "angle = 90"))
    (tmp_path / "test_renders.py").write_text(TESTS)
    return tmp_path


def files_of(folder):
    out = {}
    for root, _, names in os.walk(folder):
        for name in names:
            out[os.path.relpath(os.path.join(root, name), folder)] = open(os.path.join(root, name), "rb").read()
    return out


def test_missing_goldens_fail_then_update_writes_them_then_the_run_passes(project):
    missing = run_pytest(project)
    assert missing.returncode == 1, missing.stdout
    assert "2 failed" in missing.stdout
    # The scene, each frame and the way to accept, in pytest's own report of the failure.
    assert re.search(r"half_turn frame 0: no golden", missing.stdout), missing.stdout
    assert "to accept the frames as drawn now: pytest --versor-update missing" in missing.stdout

    updated = run_pytest(project, "--versor-update", "missing")
    assert updated.returncode == 0, updated.stdout
    assert "2 passed" in updated.stdout
    # The goldens are those `versor check --update missing` writes, with their manifest.
    run_cli("check", project / "scenes", "--golden-root", project / "by-the-command", "--update", "missing")
    assert files_of(project / "goldens") == files_of(project / "by-the-command")

    passing = run_pytest(project)
    assert passing.returncode == 0, passing.stdout
    assert "2 passed" in passing.stdout and "failed" not in passing.stdout


def test_a_changed_render_fails_with_its_frames_and_figures(project):
    assert run_pytest(project, "--versor-update", "missing").returncode == 0
    (project / "scenes" / "half_turn.toml").write_text(HALF_TURN.replace("angle = 180", "angle = 120"))
    failing = run_pytest(project)
    assert failing.returncode == 1
    assert "1 failed, 1 passed" in failing.stdout
    assert "FAILED test_renders.py::test_half_turn" in failing.stdout
    # The command's lines for the failing frames (with their figures), and only for them.
    cli = run_cli("check", project / "scenes" / "half_turn.toml", "--golden-root", project / "goldens", check=False)
    assert cli.returncode == 1
    lines = [line for line in cli.stdout.splitlines() if re.match(r"half_turn frame [12]: ", line)]
    assert len(lines) == 2
    for line in lines:
        assert line in failing.stdout
    assert "half_turn frame 0:" not in failing.stdout  # it passes
    assert "pytest --versor-update changed" in failing.stdout
    # Accepting the change: the test passes, and then passes again without updating.
    assert run_pytest(project, "--versor-update", "changed").returncode == 0
    assert run_pytest(project).returncode == 0


def test_one_report_for_the_run(project):
    assert run_pytest(project, "--versor-update", "missing").returncode == 0
    (project / "scenes" / "half_turn.toml").write_text(HALF_TURN.replace("angle = 180", "angle = 120"))
    done = run_pytest(project, "--versor-report", "report")
    assert done.returncode == 1
    assert "versor report: report/index.html, report/junit.xml" in done.stdout
    junit = ET.parse(project / "report" / "junit.xml").getroot()
    suites = {s.get("name"): s for s in junit.iter("testsuite")}
    assert set(suites) == {"half_turn", "quarter_turn"}
    assert suites["half_turn"].get("failures") == "2" and suites["quarter_turn"].get("failures") == "0"
    assert {s.get("tests") for s in suites.values()} == {"3"}
    html = (project / "report" / "index.html").read_text()
    assert "half_turn" in html and "quarter_turn" in html


def test_bad_configuration_is_a_usage_error(project):
    (project / "pytest.ini").write_text("[pytest]\nversor_golden_root = goldens\nversor_fail = lots\n")
    done = run_pytest(project)
    assert done.returncode == 4 and "versor_fail: expected a number, found 'lots'" in done.stderr
    done = run_pytest(project, "--versor-update", "sometimes")
    assert done.returncode == 4 and "--versor-update" in done.stderr
