"""Scene.sample: closed-form rotations, and `versor sample`'s numbers to the last bit."""
import json
import math

import numpy as np
import pytest

import versor
from conftest import SOURCE_DIR, run_cli


def test_half_way_through_a_half_turn_about_y_is_a_quarter_turn(half_turn):
    s = versor.load_scene(half_turn).sample()
    assert s.frames.tolist() == [0, 1, 2]
    assert s.times.tolist() == [0.0, 0.5, 1.0]
    assert s.quaternions.shape == (3, 1, 4) and s.world.shape == (3, 1, 4, 4)
    assert s.objects == ["arrow"]
    # q(0.5) = cos(45 deg) + sin(45 deg) j, w first.
    half = math.sqrt(0.5)
    np.testing.assert_allclose(s.quaternions[1, 0], [half, 0, half, 0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(s.quaternions[0, 0], [1, 0, 0, 0], rtol=0, atol=1e-15)
    # 180 degrees: w = cos(90 deg) = 0, y = sin(90 deg) = 1.
    np.testing.assert_allclose(np.abs(s.quaternions[2, 0]), [0, 0, 1, 0], rtol=0, atol=1e-15)
    # 90 degrees about +Y takes +X to -Z and +Z to +X: R = [[0,0,1],[0,1,0],[-1,0,0]].
    turn = np.array([[0, 0, 1, 0], [0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1]], dtype=float)
    np.testing.assert_allclose(s.world[1, 0], turn, rtol=0, atol=1e-15)


def test_frames_select_like_the_frames_option(half_turn):
    scene = versor.load_scene(half_turn)
    assert scene.sample(frames="0,2").frames.tolist() == [0, 2]
    assert scene.sample(frames=[2, 0]).frames.tolist() == [0, 2]  # sorted, as --frames sorts
    assert scene.sample(frames=1).times.tolist() == [0.5]
    with pytest.raises(ValueError, match="frames: "):
        scene.sample(frames=3)
    with pytest.raises(ValueError, match="frames: "):
        scene.sample(frames=[-1])
    with pytest.raises(ValueError, match="frames: "):
        scene.sample(frames="two")
    with pytest.raises(TypeError):
        scene.sample(frames=1.5)


def bits(a):
    # -0 + 0.0 is +0 and every other double stays itself: `versor sample` prints -0 as 0.
    return (np.asarray(a, dtype=np.float64) + 0.0).tobytes()


@pytest.mark.parametrize("scene_name,frames", [("demo", None), ("hierarchy", "0-20:3,40"), ("essay-rotation", None)])
def test_samples_equal_versor_samples_output_to_the_last_bit(scene_name, frames):
    path = SOURCE_DIR / "scenes" / (scene_name + ".toml")
    args = ["sample", path, "--format", "jsonl"] + (["--frames", frames] if frames else [])
    rows = [json.loads(line) for line in run_cli(*args).stdout.splitlines()]
    s = versor.load_scene(path).sample(frames=frames)
    n, objects = s.quaternions.shape[:2]
    assert len(rows) == n * objects and n > 0
    for k, row in enumerate(rows):
        f, j = divmod(k, objects)
        assert row["frame"] == s.frames[f] and row["object"] == s.objects[j]
        assert bits([row["time"]]) == bits([s.times[f]])
        assert bits(row["wxyz"]) == bits(s.quaternions[f, j]), (row["frame"], row["object"])
        # "world" lists the matrix column by column.
        assert bits(np.array(row["world"]).reshape(4, 4).T) == bits(s.world[f, j]), (row["frame"], row["object"])
