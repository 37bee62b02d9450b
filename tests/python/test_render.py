"""Scene.render and Scene.render_sequence: the pixels and the files `versor render` makes."""
import filecmp
import os
import threading
import time

import numpy as np
import pytest

import versor
from conftest import run_cli
from png_reading import read_png


def cli_frames(scene, out, *args):
    run_cli("render", scene, "-o", out, "-q", *args)
    return sorted(p for p in os.listdir(out) if p.endswith(".png"))


def test_a_rendered_frame_is_rgba_of_the_scenes_size_and_shows_the_object(half_turn):
    pixels = versor.load_scene(half_turn).render(1)
    assert pixels.shape == (48, 64, 4) and pixels.dtype == np.uint8
    colours = np.unique(pixels.reshape(-1, 4), axis=0)
    assert len(colours) > 2, "an arrow in front of the background has more than one colour"
    assert (pixels[..., 3] == 255).all(), "the background is opaque"


def test_rendered_frames_equal_the_commands_frame_pixels(tmp_path, half_turn):
    scene = versor.load_scene(half_turn)
    names = cli_frames(half_turn, tmp_path / "cli")
    assert len(names) == scene.frame_count
    for frame, name in enumerate(names):
        from_file = read_png(tmp_path / "cli" / name)
        drawn = scene.render(frame)
        assert from_file.shape[2] == 3
        assert np.array_equal(drawn[..., :3], from_file), "frame %d" % frame
    # The turn shows: frame 0 and frame 1 differ.
    assert not np.array_equal(scene.render(0), scene.render(1))


def test_a_frame_outside_the_scene_is_an_index_error(half_turn):
    with pytest.raises(IndexError, match="frames 0 to 2"):
        versor.load_scene(half_turn).render(3)


def test_an_unknown_backend_is_a_value_error_naming_the_choices(half_turn):
    with pytest.raises(ValueError, match="osmesa"):
        versor.load_scene(half_turn).render(0, backend="vulkan")


def test_render_sequence_writes_the_commands_bytes_and_manifest(tmp_path, half_turn):
    names = cli_frames(half_turn, tmp_path / "cli", "--frames", "0-2")
    written = versor.load_scene(half_turn).render_sequence(tmp_path / "py", frames="0-2")
    assert [os.path.basename(p) for p in written] == names
    for name in names + ["versor-manifest-0-of-1.json"]:
        assert filecmp.cmp(tmp_path / "cli" / name, tmp_path / "py" / name, shallow=False), name


def test_render_sequence_honours_the_pattern_and_frames(tmp_path, half_turn):
    written = versor.load_scene(half_turn).render_sequence(tmp_path / "out", frames=[2], pattern="turn_##.png")
    assert written == [str(tmp_path / "out" / "turn_02.png")]
    assert sorted(p for p in os.listdir(tmp_path / "out") if p.endswith(".png")) == ["turn_02.png"]
    with pytest.raises(ValueError, match="pattern: "):
        versor.load_scene(half_turn).render_sequence(tmp_path / "bad", pattern="no-number.png")


def test_render_sequence_into_a_file_is_a_value_error(tmp_path, half_turn):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(ValueError):
        versor.load_scene(half_turn).render_sequence(blocker)


def test_other_threads_run_while_a_sequence_renders(tmp_path, half_turn):
    # The GIL released while drawing: a Python thread counts on meanwhile.
    scene = versor.load_scene(half_turn, fps=60)  # 61 frames
    ticks, done = [0], threading.Event()

    def count():
        while not done.is_set():
            ticks[0] += 1
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    start = ticks[0]
    try:
        scene.render_sequence(tmp_path / "out")
        during = ticks[0] - start
    finally:
        done.set()
        counter.join()
    assert during > 10, "the counting thread ran %d times while the frames were drawn" % during


def test_ctrl_c_stops_a_sequence_with_whole_frames_and_their_manifest(tmp_path, half_turn):
    import json
    import signal

    from png_reading import read_png as read

    scene = versor.load_scene(half_turn, fps=1000)  # 1001 frames
    out = tmp_path / "out"
    started, done = threading.Event(), threading.Event()

    def interrupt_once_a_frame_is_on_disk():
        while not done.is_set():
            if out.is_dir() and any(p.endswith(".png") for p in os.listdir(out)):
                os.kill(os.getpid(), signal.SIGINT)
                return
            started.set()
            time.sleep(0.001)

    watcher = threading.Thread(target=interrupt_once_a_frame_is_on_disk)
    watcher.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            started.wait()
            scene.render_sequence(out)
    finally:
        done.set()
        watcher.join()
    frames = sorted(p for p in os.listdir(out) if p.endswith(".png"))
    assert 0 < len(frames) < scene.frame_count, "stopped part way: %d frames" % len(frames)
    for name in frames:
        assert read(out / name).shape == (48, 64, 3), name
    manifest = json.loads((out / "versor-manifest-0-of-1.json").read_text())
    assert sorted(f["file"] for f in manifest["files"]) == frames


def test_a_longer_renders_frames_are_refused_unless_clean_removes_them(tmp_path, half_turn):
    out = tmp_path / "out"
    versor.load_scene(half_turn, fps=4).render_sequence(out)  # 1 s at 4 fps: frames 0 to 4
    short = versor.load_scene(half_turn)                      # frames 0 to 2
    with pytest.raises(ValueError, match=r"holds 2 frames of pattern frame_####.png beyond this scene's 3.*frame_0003.png, frame_0004.png.*clean=True"):
        short.render_sequence(out)
    assert sorted(p for p in os.listdir(out) if p.endswith(".png"))[-1] == "frame_0004.png", "nothing was removed"
    short.render_sequence(out, clean=True)
    assert sorted(p for p in os.listdir(out) if p.endswith(".png")) == ["frame_0000.png", "frame_0001.png", "frame_0002.png"]
