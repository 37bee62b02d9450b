"""docs/python.md's examples run as written, in a folder of their own that holds the source
tree's scenes/ (so out/ is made there, not in the source tree)."""
import os
import re

import pytest

from conftest import SOURCE_DIR

DOC = SOURCE_DIR / "docs" / "python.md"
EXAMPLES = re.findall(r"```python\n(.*?)```", DOC.read_text(), re.S)


def test_the_page_has_examples():
    assert len(EXAMPLES) >= 4
    assert any("Scene.build" in e for e in EXAMPLES) and any("versor.check" in e for e in EXAMPLES)


@pytest.mark.parametrize("index", range(len(EXAMPLES)))
def test_an_example_runs(index, tmp_path, monkeypatch, capsys):
    (tmp_path / "scenes").symlink_to(SOURCE_DIR / "scenes")
    monkeypatch.chdir(tmp_path)
    exec(compile(EXAMPLES[index], "%s example %d" % (DOC, index + 1), "exec"), {})
    if "render_sequence" in EXAMPLES[index]:
        assert sorted(os.listdir(tmp_path / "out" / "demo"))[:2] == ["frame_0000.png", "frame_0001.png"]
    out = capsys.readouterr().out
    if "bad.toml" in EXAMPLES[index]:
        # bad.toml does not exist: the message names it, at line 0, column 0 (not known).
        assert out.startswith("bad.toml:0:0: cannot open the scene file")
    if "Scene.build" in EXAMPLES[index]:
        # The zero quaternion of the second key's row: the file's message for it.
        assert out.startswith("object[0].keys[1].wxyz - ")
    if "versor.check" in EXAMPLES[index]:
        assert out == "versor check: 4 of 4 frames pass, 1 of 1 scenes pass\n"


README = SOURCE_DIR / "README.md"


def readme_pytest_example():
    section = README.read_text().split("## From Python and pytest", 1)[1].split("\n## ", 1)[0]
    [example] = re.findall(r"```python\n(.*?)```", section, re.S)
    return example


def test_the_readme_pytest_example_is_ten_lines_or_so():
    assert 8 <= len(readme_pytest_example().splitlines()) <= 12


def test_the_readme_pytest_example_runs_as_written(tmp_path):
    """The README's example as tests/test_renders.py of a project with scenes/, the repository's
    goldens in tests/golden/ and the pytest.ini it names: pytest passes, once the built scene's
    goldens are written by --versor-update missing (the turntable's are the repository's own)."""
    import shutil
    import subprocess
    import sys

    (tmp_path / "scenes").mkdir()
    shutil.copy(SOURCE_DIR / "scenes" / "turntable.toml", tmp_path / "scenes")
    shutil.copytree(SOURCE_DIR / "tests" / "golden" / "turntable", tmp_path / "tests" / "golden" / "turntable")
    (tmp_path / "tests" / "test_renders.py").write_text(readme_pytest_example())
    (tmp_path / "pytest.ini").write_text("[pytest]\nversor_golden_root = tests/golden\n")

    def pytest_run(*args):
        return subprocess.run([sys.executable, "-m", "pytest", "-p", "versor.pytest", "-p", "no:cacheprovider", *args],
                              cwd=tmp_path, capture_output=True, text=True, env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))

    first = pytest_run()
    assert first.returncode == 1 and "1 failed, 1 passed" in first.stdout, first.stdout  # imu_track has no goldens yet
    assert "imu_track frame 0: no golden" in first.stdout
    assert pytest_run("--versor-update", "missing").returncode == 0
    assert sorted(os.listdir(tmp_path / "tests" / "golden" / "imu_track"))[:2] == ["frame_0000.png", "frame_0001.png"]
    done = pytest_run()
    assert done.returncode == 0 and "2 passed" in done.stdout, done.stdout
