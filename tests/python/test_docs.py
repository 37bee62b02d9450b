"""docs/python.md's examples run as written, in a folder of their own that holds the source
tree's scenes/ (so out/ is made there, not in the source tree)."""
import os
import re

import pytest

from conftest import SOURCE_DIR

DOC = SOURCE_DIR / "docs" / "python.md"
EXAMPLES = re.findall(r"```python\n(.*?)```", DOC.read_text(), re.S)


def test_the_page_has_examples():
    assert len(EXAMPLES) >= 2


@pytest.mark.parametrize("index", range(len(EXAMPLES)))
def test_an_example_runs(index, tmp_path, monkeypatch, capsys):
    (tmp_path / "scenes").symlink_to(SOURCE_DIR / "scenes")
    monkeypatch.chdir(tmp_path)
    exec(compile(EXAMPLES[index], "%s example %d" % (DOC, index + 1), "exec"), {})
    if "render_sequence" in EXAMPLES[index]:
        assert sorted(os.listdir(tmp_path / "out" / "demo"))[:2] == ["frame_0000.png", "frame_0001.png"]
    if "SceneError" in EXAMPLES[index]:
        # bad.toml does not exist: the message names it, at line 0, column 0 (not known).
        assert capsys.readouterr().out.startswith("bad.toml:0:0: cannot open the scene file")
