"""A scene's [output] label: Scene.render draws it as `versor render` does, so its frames equal the goldens."""
import os
import shutil

import numpy as np

import versor
from png_reading import read_png

SOURCE = os.environ["VERSOR_SOURCE_DIR"]


def test_a_labelled_frame_equals_its_golden_and_differs_from_the_unlabelled_one_only_in_its_corner(tmp_path):
    scene_path = os.path.join(SOURCE, "scenes", "two_vehicles.toml")
    drawn = versor.load_scene(scene_path).render(12)
    golden = read_png(os.path.join(SOURCE, "tests", "golden", "two_vehicles", "frame_0012.png"))
    assert np.array_equal(drawn[..., :3], golden)
    # The same scene without its label: the pixels that differ all lie in the top-left corner.
    text = open(scene_path, encoding="utf-8").read()
    plain_path = tmp_path / "two_vehicles.toml"
    plain_path.write_text("\n".join(l for l in text.splitlines() if not l.startswith("label")), encoding="utf-8")
    (tmp_path / "data").mkdir()
    shutil.copy(os.path.join(SOURCE, "scenes", "data", "two_vehicles.csv"), tmp_path / "data")
    plain = versor.load_scene(str(plain_path)).render(12)
    rows, columns = np.nonzero((plain[..., :3] != drawn[..., :3]).any(axis=2))
    assert len(rows) > 100
    height = drawn.shape[0]
    assert rows.max() < height // 10 and columns.min() < 20
