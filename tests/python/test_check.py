"""versor.check: the goldens, report, JUnit and summary of `versor check` for the same run, and the
figures of each frame, recomputed here from the PNG files with numpy."""
import os
import re
import shlex
import shutil

import numpy as np
import pytest

import versor
from conftest import HALF_TURN, run_cli
from png_reading import read_png

SCENE_FILES = ("index.html", "junit.xml", "report.json")


@pytest.fixture
def suite(tmp_path, monkeypatch):
    """A folder with the scene half_turn.toml, goldens made by the command, and the folders' names
    relative to it (so both sides see the same paths and the same words in their reports)."""
    monkeypatch.chdir(tmp_path)
    (tmp_path / "scenes").mkdir()
    (tmp_path / "scenes" / "half_turn.toml").write_text(HALF_TURN)
    run_cli("check", "scenes/half_turn.toml", "--golden-root", "golden", "--update", "missing")
    return tmp_path


def files_of(folder):
    out = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            out[os.path.relpath(path, folder)] = open(path, "rb").read()
    return out


def same_files(files, cli_files):
    """The two reports' files, byte for byte, but for the seconds each frame took (JUnit's time
    attribute, report.json's "seconds"), which no two runs share: both must still give every
    frame a number."""
    assert files.keys() == cli_files.keys()
    timed = re.compile(rb'time="(\d+\.\d{3})"')
    for name in files:
        mine, theirs = files[name], cli_files[name]
        if name == "junit.xml":
            assert len(timed.findall(mine)) == len(timed.findall(theirs)) == mine.count(b"<testcase ") > 0
            mine, theirs = timed.sub(b'time=""', mine), timed.sub(b'time=""', theirs)
        if name == "report.json":
            seconds = re.compile(rb'"seconds": ([0-9.e+-]+)')
            assert len(seconds.findall(mine)) == len(seconds.findall(theirs)) == mine.count(b'"frame": ') > 0
            mine, theirs = seconds.sub(b'"seconds": 0', mine), seconds.sub(b'"seconds": 0', theirs)
        assert mine == theirs, name


def both(cli_args, **python_args):
    """Runs the command with --report cli and versor.check with report=python, into folders of the same
    name in turn (the report names its own folder nowhere, but both see 'report'); their files."""
    done = run_cli("check", *cli_args, "--report", "report", "--summary", "summary.md", check=False)
    cli_files, cli_summary = files_of("report"), open("summary.md", "rb").read()
    shutil.rmtree("report")
    os.remove("summary.md")
    result = versor.check(report="report", summary="summary.md", **python_args)
    return done, cli_files, cli_summary, result, files_of("report"), open("summary.md", "rb").read()


def test_a_passing_check_writes_the_commands_report(suite):
    done, cli_files, cli_summary, result, files, summary = both(
        ["scenes/half_turn.toml", "--golden-root", "golden"], scenes="scenes/half_turn.toml", golden_root="golden")
    assert done.returncode == 0 and result.status == 0 and result.passed
    [scene] = result.scenes
    assert scene.name == "half_turn" and scene.status == "passed"
    assert [f.frame for f in scene.frames] == [0, 1, 2] and {f.status for f in scene.frames} == {"exact"}
    assert set(SCENE_FILES) <= files.keys()
    same_files(files, cli_files)
    assert summary == cli_summary


def test_a_failing_check_has_the_commands_figures_and_files(suite):
    # The same scene name, now turning 90 degrees instead of 180: frames 1 and 2 differ, frame 0 not.
    (suite / "scenes" / "half_turn.toml").write_text(HALF_TURN.replace("angle = 180", "angle = 90"))
    done, cli_files, cli_summary, result, files, summary = both(
        ["scenes/half_turn.toml", "--golden-root", "golden"], scenes=["scenes/half_turn.toml"], golden_root="golden")
    assert done.returncode == 1 and result.status == 1 and not result.passed
    [scene] = result.scenes
    assert scene.status == "failed" and [f.status for f in scene.frames] == ["exact", "fail", "fail"]
    assert scene.failing == 2
    same_files(files, cli_files)
    assert summary == cli_summary
    # The command's lines for the frames are the messages.
    for f in scene.frames:
        assert "half_turn frame %d: %s" % (f.frame, f.message) in done.stdout
    # With a report, the frames it kept are accepted from it (versor accept), as the command says.
    assert scene.accept_command == "versor accept report --scene half_turn"
    assert "to accept this scene's frames as they are now: " + scene.accept_command in done.stdout
    # The figures, from the two PNG files: per-channel errors in 0..1.
    for f in scene.frames[1:]:
        golden = read_png(f.golden).astype(float)
        assert f.actual.startswith(os.path.join("report", "scenes", "half_turn", ""))  # kept in the report
        actual = read_png(f.actual).astype(float)
        error = np.abs(golden - actual) / 255
        assert f.max_error == pytest.approx(error.max(), abs=1e-6) and f.max_error > 0.1
        assert f.mean_error == pytest.approx(error.mean(), rel=1e-5)
        x, y, channel = f.max_at
        assert error[y, x, channel] == pytest.approx(error.max(), abs=1e-6)
        different = (error > scene.tolerances["fail"]).any(axis=-1)
        assert f.differing == different.sum() and f.compared == different.size
        assert f.differing_percent == pytest.approx(100 * different.mean(), rel=1e-9) and f.differing > 0


def test_a_failing_check_is_accepted_from_its_report(suite):
    (suite / "scenes" / "half_turn.toml").write_text(HALF_TURN.replace("angle = 180", "angle = 90"))
    failed = versor.check("scenes/half_turn.toml", golden_root="golden", report="report")
    assert failed.status == 1 and failed.scenes[0].accept_command == "versor accept report --scene half_turn"
    frames = failed.scenes[0].frames
    assert [f.status for f in frames] == ["exact", "fail", "fail"]
    golden = lambda frame: open(os.path.join("golden", "half_turn", "frame_%04d.png" % frame), "rb").read()
    passing, kept = golden(0), {f.frame: open(f.actual, "rb").read() for f in frames if f.status == "fail"}
    # The command takes the report versor.check wrote: its failing frames become the goldens, not drawn again.
    run_cli(*shlex.split(failed.scenes[0].accept_command)[1:])
    assert golden(0) == passing and kept.keys() == {1, 2}
    for frame, png in kept.items():
        assert golden(frame) == png
    assert versor.check("scenes/half_turn.toml", golden_root="golden").passed


def test_golden_root_placeholders_and_report_images_are_the_commands(suite):
    # {backend} names the GL that draws: the command and versor.check write the same folder.
    run_cli("check", "scenes/half_turn.toml", "--golden-root", "cli/{backend}", "--update", "missing")
    made = versor.check("scenes/half_turn.toml", golden_root="py/{backend}", update="missing")
    [backend] = os.listdir("cli")
    assert backend in ("egl-device", "egl-surfaceless", "osmesa") and os.listdir("py") == [backend]
    assert made.passed and files_of(os.path.join("py", backend)) == files_of(os.path.join("cli", backend))
    # report_images='all' embeds every frame, as --report-images all does: the same files.
    done, cli_files, cli_summary, result, files, summary = both(
        ["scenes/half_turn.toml", "--golden-root", "py/{backend}", "--report-images", "all"],
        scenes="scenes/half_turn.toml", golden_root="py/{backend}", report_images="all")
    assert done.returncode == 0 and result.passed and summary == cli_summary
    same_files(files, cli_files)
    thumbnails = versor.check("scenes/half_turn.toml", golden_root="py/{backend}", report="thumbs")
    assert files_of("thumbs")["index.html"] != files["index.html"]
    assert thumbnails.passed
    with pytest.raises(ValueError, match="report_images: expected 'failed' or 'all', found 'some'"):
        versor.check("scenes/half_turn.toml", golden_root="golden", report="report", report_images="some")


def test_missing_goldens_fail_and_update_missing_writes_the_commands_goldens(suite):
    result = versor.check("scenes/half_turn.toml", golden_root="fresh")
    assert result.status == 1 and [f.status for f in result.scenes[0].frames] == ["missing"] * 3
    updated = versor.check("scenes/half_turn.toml", golden_root="fresh", update="missing")
    assert updated.status == 0 and [f.status for f in updated.scenes[0].frames] == ["updated"] * 3
    assert len(updated.scenes[0].written) == 3 and updated.scenes[0].manifest_written
    # The goldens and their manifest, byte for byte those the command wrote.
    assert files_of("fresh") == files_of("golden")
    assert versor.check("scenes/half_turn.toml", golden_root="fresh").passed


def test_a_scene_built_in_code_is_checked_under_its_name(suite):
    scene = versor.Scene.build(
        [{"name": "arrow", "mesh": "arrow", "keys": {"times": [0.0, 1.0], "axis": [[0, 1, 0], [0, 1, 0]], "angle": [0, 180]}}],
        output={"size": [64, 48], "fps": 2, "frames": 3, "samples": 1}, name="half_turn")
    result = versor.check(scene, golden_root="golden")
    assert result.passed and [f.status for f in result.scenes[0].frames] == ["exact"] * 3
    assert result.scenes[0].accept_command == ""  # no file the command could be given


def test_a_scene_that_does_not_load_is_not_checked_as_the_command_says(suite):
    (suite / "scenes" / "broken.toml").write_text("[[object]]\nname = 3\n")
    done = run_cli("check", "scenes", "--golden-root", "golden", check=False)
    result = versor.check("scenes", golden_root="golden")
    assert done.returncode == result.status == 2
    broken = [s for s in result.scenes if s.name == "broken"][0]
    assert broken.status == "not checked" and broken.line == 2
    assert "scene broken: NOT CHECKED: %s" % broken.problem in done.stdout
    assert [s.name for s in result.scenes] == ["broken", "half_turn"]


def test_bad_arguments_are_refused_with_the_commands_words(suite):
    with pytest.raises(ValueError, match="either golden"):
        versor.check("scenes/half_turn.toml", golden="golden/half_turn", golden_root="golden")
    done = run_cli("check", "scenes/half_turn.toml", "--golden-root", "golden", "--update", "sometimes", check=False)
    with pytest.raises(ValueError) as e:
        versor.check("scenes/half_turn.toml", golden_root="golden", update="sometimes")
    assert done.returncode == 2 and str(e.value) == done.stderr.strip().replace("versor check: --update: ", "update: ")
    with pytest.raises(ValueError, match="no tolerance named \"fial\""):
        versor.check("scenes/half_turn.toml", golden_root="golden", tolerances={"fial": 0.1})
    with pytest.raises(ValueError, match="scenes: nowhere: a folder|no scene matches"):
        versor.check("nowhere/*.toml", golden_root="golden")


def test_tolerances_loosen_the_check(suite):
    (suite / "scenes" / "half_turn.toml").write_text(HALF_TURN.replace("angle = 180", "angle = 90"))
    assert not versor.check("scenes/half_turn.toml", golden_root="golden").passed
    loose = versor.check("scenes/half_turn.toml", golden_root="golden", tolerances={"fail": 1, "hard_fail": 1, "mean_fail": 1})
    assert loose.passed and loose.scenes[0].tolerances["fail"] == 1
