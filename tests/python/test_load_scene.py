"""versor.load_scene: the scene's facts, and SceneError carrying the CLI's messages."""
import warnings

import pytest

import versor
from conftest import SOURCE_DIR, run_cli


def test_a_scene_loads_with_its_output_settings_and_objects(half_turn):
    scene = versor.load_scene(half_turn)
    assert (scene.width, scene.height, scene.fps, scene.frame_count, scene.samples) == (64, 48, 2.0, 3, 1)
    assert scene.objects == ["arrow"]
    assert scene.name == "half_turn"
    assert scene.file == str(half_turn)


def test_fps_overrides_the_scenes_frame_rate_and_keeps_its_seconds(half_turn):
    # `frames = 3` at 2 fps spans 1 s; at 10 fps that is ceil(1 * 10) + 1 = 11 frames.
    assert versor.load_scene(half_turn, fps=10).frame_count == 11


def test_a_bad_value_raises_scene_error_at_its_line_and_column(tmp_path, half_turn):
    text = half_turn.read_text().replace("angle = 180", 'angle = "half"')
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    lines = text.splitlines()
    line = next(i for i, l in enumerate(lines, 1) if '"half"' in l)
    with pytest.raises(versor.SceneError) as raised:
        versor.load_scene(bad)
    e = raised.value
    assert e.file == str(bad)
    assert e.line == line
    # The column of the value (1-based), where the number was expected.
    assert e.column == lines[line - 1].index('"half"') + 1
    assert e.error_count == 1
    assert e.path == "object[0].keys[1].angle"  # the second key of the first object
    assert '"half"' in e.message
    # str() is what the command line prints for the same file, word for word.
    cli = run_cli("sample", bad, check=False)
    assert cli.returncode == 2
    assert str(e) == cli.stderr.rstrip("\n")
    assert str(e).splitlines()[-1] == "%s: 1 error" % bad


def test_every_error_is_in_the_message_and_the_first_in_the_attributes(tmp_path, half_turn):
    text = half_turn.read_text().replace("fps = 2", "fps = -2").replace('mesh = "arrow"', 'mesh = "no-such-shape"')
    bad = tmp_path / "two.toml"
    bad.write_text(text)
    with pytest.raises(versor.SceneError) as raised:
        versor.load_scene(bad)
    e = raised.value
    assert e.error_count == 2
    assert e.line == text.splitlines().index("fps = -2") + 1
    assert str(e).count(": error: ") == 2
    assert isinstance(e, ValueError)


def test_a_missing_file_is_a_scene_error_naming_it(tmp_path):
    missing = tmp_path / "missing.toml"
    with pytest.raises(versor.SceneError) as raised:
        versor.load_scene(missing)
    assert raised.value.file == str(missing)
    assert str(missing) in str(raised.value)


def test_warnings_are_python_warnings(tmp_path, half_turn):
    # 0 to 180 degrees between quaternion keys has no shortest direction: versor warns.
    text = half_turn.read_text().replace("axis = [0, 1, 0]\nangle = 0", "wxyz = [1, 0, 0, 0]")
    text = text.replace("axis = [0, 1, 0]\nangle = 180", "wxyz = [0, 0, 1, 0]")
    path = tmp_path / "warns.toml"
    path.write_text(text)
    expected = [l for l in run_cli("validate", path).stderr.splitlines() if ": warning: " in l]
    assert expected, "the command warns of this scene"
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        versor.load_scene(path)
    assert [str(w.message) for w in caught if issubclass(w.category, UserWarning)] == expected


def test_the_demo_scene_loads_from_the_source_tree():
    scene = versor.load_scene(SOURCE_DIR / "scenes" / "demo.toml")
    assert scene.frame_count == 135  # duration 4.5 s at 30 fps: "the 135-frame sequence"
    assert "cube" in scene.objects
    assert "Scene" in repr(scene)


def test_help_describes_the_scene_and_its_methods():
    text = versor.Scene.__doc__ + versor.Scene.sample.__doc__ + versor.Scene.render.__doc__
    for word in ("load_scene", "frames", "GIL", "uint8"):
        assert word in text
    assert "line" in versor.SceneError.__doc__ and "column" in versor.SceneError.__doc__
