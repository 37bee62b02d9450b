"""Scene.build: scenes made in code, with numpy keys and meshes, checked by the scene file's rules.

Expected rotations come from closed forms computed here (Hamilton products, slerp), and a built
scene's messages are compared with those of the same scene written as a file."""
import math
import re

import numpy as np
import pytest

import versor

OUTPUT = {"size": [32, 24], "fps": 4, "frames": 9, "samples": 1}


def qmul(a, b):
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])


def about(axis, degrees):
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    h = math.radians(degrees) / 2
    return np.concatenate([[math.cos(h)], math.sin(h) * a])


def slerp(q0, q1, s):
    q0, q1 = np.asarray(q0, float), np.asarray(q1, float)
    d = float(np.dot(q0, q1))
    if d < 0:  # the shortest path
        q1, d = -q1, -d
    theta = math.acos(min(1.0, d))
    if theta < 1e-12:
        return q0
    return (math.sin((1 - s) * theta) * q0 + math.sin(s * theta) * q1) / math.sin(theta)


def same_rotation(a, b, atol=1e-12):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return min(np.abs(a - b).max(), np.abs(a + b).max()) <= atol


def test_wxyz_columns_interpolate_by_slerp_between_the_keys():
    times = np.array([0.0, 1.0, 2.0])
    keys = np.array([[1, 0, 0, 0], about([0, 1, 0], 90), about([1, 1, 0], 120)])
    scene = versor.Scene.build([{"name": "a", "mesh": "arrow", "keys": {"times": times, "wxyz": keys}}], output=OUTPUT)
    s = scene.sample()
    assert s.times.tolist() == [f / 4 for f in range(9)]
    for f, t in enumerate(s.times):
        k = min(int(t), 1)
        expected = slerp(keys[k], keys[k + 1], t - k)
        assert same_rotation(s.quaternions[f, 0], expected), (f, s.quaternions[f, 0], expected)


def test_xyzw_columns_are_the_same_rotations_w_last():
    times = np.linspace(0, 2, 5)
    wxyz = np.array([about([0, 0, 1], 40 * i) for i in range(5)])
    built = [versor.Scene.build([{"name": "a", "mesh": "cube", "keys": {"times": times, form: rows}}], output=OUTPUT).sample()
             for form, rows in (("wxyz", wxyz), ("xyzw", np.roll(wxyz, -1, axis=1)))]
    assert built[0].quaternions.tobytes() == built[1].quaternions.tobytes()
    for i, t in enumerate(times):
        f = int(round(t * 4))
        assert same_rotation(built[0].quaternions[f, 0], wxyz[i])


@pytest.mark.parametrize("convention", ["intrinsic", "extrinsic"])
def test_euler_columns_with_order_and_convention(convention):
    angles = np.array([[10.0, 20.0, 30.0], [-45.0, 90.0, 45.0], [170.0, -5.0, 60.0]])
    times = np.array([0.0, 1.0, 2.0])
    scene = versor.Scene.build(
        [{"name": "a", "mesh": "cube", "keys": {"times": times, "euler": angles, "order": "ZYX", "convention": convention}}],
        output=OUTPUT)
    s = scene.sample(frames=[0, 4, 8])  # the key times exactly: each key's own rotation
    for i, (a, b, c) in enumerate(angles):
        qz, qy, qx = about([0, 0, 1], a), about([0, 1, 0], b), about([1, 0, 0], c)
        # conventions.md: intrinsic ABC is q_A q_B q_C; extrinsic ABC is q_C q_B q_A.
        expected = qmul(qmul(qz, qy), qx) if convention == "intrinsic" else qmul(qmul(qx, qy), qz)
        assert same_rotation(s.quaternions[i, 0], expected), (i, s.quaternions[i, 0], expected)


def test_axis_and_angle_columns_keep_whole_turns():
    # 0 to 720 degrees about one axis is two whole turns (scene-format.md, multi-turn).
    scene = versor.Scene.build(
        [{"name": "a", "mesh": "cube", "keys": {"times": [0.0, 2.0], "axis": [[0, 1, 0], [0, 1, 0]], "angle": [0, 720]}}],
        output=OUTPUT)
    s = scene.sample()
    for f, t in enumerate(s.times):
        assert same_rotation(s.quaternions[f, 0], about([0, 1, 0], 360 * t))


def test_a_built_scene_samples_and_renders_as_its_scene_file_does(tmp_path):
    (tmp_path / "spin.toml").write_text("""\
[output]
size = [32, 24]
fps = 4
frames = 9
samples = 1

[[light]]
direction = [-1, -2, -1]

[[object]]
name = "box"
mesh = { shape = "torus", segments = 12, rings = 8 }
color = "#3366cc"
keys = [{ time = 0.0, wxyz = [1, 0, 0, 0] }, { time = 2.0, axis = [0, 1, 1], angle = 150, ease = "ease-in-out" }]
""")
    from_file = versor.load_scene(tmp_path / "spin.toml")
    built = versor.Scene.build(
        [{"name": "box", "mesh": {"shape": "torus", "segments": 12, "rings": 8}, "color": "#3366cc",
          "keys": [{"time": 0.0, "wxyz": [1, 0, 0, 0]}, {"time": 2.0, "axis": [0, 1, 1], "angle": 150, "ease": "ease-in-out"}]}],
        output=OUTPUT, lights=[{"direction": [-1, -2, -1]}], name="spin")
    assert built.name == "spin" and built.frame_count == from_file.frame_count == 9
    a, b = built.sample(), from_file.sample()
    assert a.quaternions.tobytes() == b.quaternions.tobytes() and a.world.tobytes() == b.world.tobytes()
    assert np.array_equal(built.render(5), from_file.render(5))


def tetrahedron():
    vertices = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float)
    triangles = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    return vertices, triangles


def test_a_mesh_of_numpy_arrays_draws_as_the_same_mesh_file(tmp_path):
    vertices, triangles = tetrahedron()
    # An OFF file of the same mesh, without normals: drawn flat, as the arrays are.
    lines = ["OFF", "%d %d 0" % (len(vertices), len(triangles))]
    lines += ["%r %r %r" % tuple(v) for v in vertices] + ["3 %d %d %d" % tuple(t) for t in triangles]
    (tmp_path / "tetra.off").write_text("\n".join(lines) + "\n")
    rotation = {"axis": [1, 2, 3], "angle": 40}
    common = {"name": "t", "rotation": rotation, "color": [0.9, 0.5, 0.1]}
    arrays = versor.Scene.build([dict(common, mesh={"vertices": vertices, "triangles": triangles})], output=OUTPUT)
    file = versor.Scene.build([dict(common, mesh="tetra.off")], output=OUTPUT, base_directory=tmp_path)
    pixels = arrays.render(0)
    assert np.array_equal(pixels, file.render(0))
    assert (pixels[..., :3] != pixels[0, 0, :3]).any(axis=-1).sum() > 20  # the mesh is drawn


def message_of(error):
    """A SceneError's first message without its place (a file has line and column, a built scene none)."""
    return error.value.path, error.value.message


@pytest.mark.parametrize("table,built", [
    ('keys = [{ time = 0.0, axis = [0, 1, 0], angle = "ninety" }]',
     {"keys": [{"time": 0.0, "axis": [0, 1, 0], "angle": "ninety"}]}),
    ('keys = [{ time = 1.0, wxyz = [1, 0, 0, 0] }, { time = 0.5, wxyz = [1, 0, 0, 0] }]',
     {"keys": {"times": np.array([1.0, 0.5]), "wxyz": np.array([[1, 0, 0, 0], [1, 0, 0, 0]])}}),
    ('keys = [{ time = 0.0, wxyz = [0, 0, 0, 0] }]', {"keys": {"times": [0.0], "wxyz": np.zeros((1, 4))}}),
    ('keys = [{ time = 0.0, euler = [1, 2, 3], order = "zyx" }]',
     {"keys": {"times": [0.0], "euler": [[1, 2, 3]], "order": "zyx"}}),
    ('rotaton = { axis = [0, 1, 0], angle = 3 }', {"rotaton": {"axis": [0, 1, 0], "angle": 3}}),
    ('mesh = "cubee"', {"mesh": "cubee"}),
    ('scale = 0', {"scale": 0}),
])
def test_errors_are_the_scene_files_messages(tmp_path, table, built):
    (tmp_path / "bad.toml").write_text('[[object]]\nname = "a"\n%s\n' % table)
    with pytest.raises(versor.SceneError) as from_file:
        versor.load_scene(tmp_path / "bad.toml")
    obj = {"name": "a"}
    obj.update(built)
    with pytest.raises(versor.SceneError) as from_code:
        versor.Scene.build([obj], base_directory=tmp_path, name="bad")
    assert message_of(from_code) == message_of(from_file)
    assert from_code.value.file == "bad" and from_code.value.line == 0
    # Its text is the messages as `versor validate` prints them, the place being the scene's name.
    first = str(from_code.value).splitlines()[0]
    assert first.startswith("bad: error: %s: " % from_code.value.path)


def test_too_many_keys_is_the_limit_of_a_file():
    times = np.arange(100_001) / 1000.0
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build([{"name": "a", "mesh": "cube", "keys": {"times": times, "wxyz": np.tile([1.0, 0, 0, 0], (len(times), 1))}}])
    # scene-format.md: 100,000 keys an object.
    assert e.value.path == "object[0].keys" and e.value.message == "at most 100000 keys an object"


@pytest.mark.parametrize("change,message", [
    (lambda v, t: (v, np.array([[0, 1, 4]])), "the arrays: triangle 0 uses a vertex past the 4 vertices"),
    (lambda v, t: (v, np.array([[0, 1, 2], [0, -1, 2]])), "the arrays: triangle 1 uses the vertex -1; vertices count from 0"),
    (lambda v, t: (np.array([[0, 0, 0], [1, 0, 0], [0, math.inf, 0]]), np.array([[0, 1, 2]])), "the arrays: vertex 2 is not finite"),
    (lambda v, t: (np.array([[0, 0, 0], [1, 0, 0], [0, 1e300, 0]]), np.array([[0, 1, 2]])), "the arrays: vertex 2 is not finite"),
    (lambda v, t: (v, np.zeros((0, 3), dtype=int)), "the arrays: the file has no triangles"),
])
def test_mesh_arrays_are_checked_as_mesh_files_are(change, message):
    vertices, triangles = change(*tetrahedron())
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build([{"name": "t", "mesh": {"vertices": vertices, "triangles": triangles}}])
    assert e.value.path == "object[0].mesh" and e.value.message == message


@pytest.mark.parametrize("mesh,path,pattern", [
    ({"vertices": np.zeros((4, 2)), "triangles": [[0, 1, 2]]}, "object[0].mesh.vertices", r"shape \(N, 3\), found one of shape \(4, 2\)"),
    ({"vertices": np.zeros((4, 3)), "triangles": [[0.0, 1.0, 2.0]]}, "object[0].mesh.triangles", "integer vertex indices"),
    ({"vertices": np.zeros((4, 3))}, "object[0].mesh", "missing `triangles`"),
    ({"vertices": np.zeros((4, 3)), "triangles": [[0, 1, 2]], "normals": []}, "object[0].mesh.normals", "nothing else"),
])
def test_mesh_arrays_of_the_wrong_shape(mesh, path, pattern):
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build([{"name": "t", "mesh": mesh}])
    assert e.value.path == path and re.search(pattern, e.value.message)


def test_key_columns_of_other_lengths_and_values_python_cannot_write_as_toml():
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build([{"name": "a", "keys": {"times": [0.0, 1.0], "wxyz": [[1, 0, 0, 0]]}}])
    assert e.value.path == "object[0].keys.wxyz" and e.value.message == "1 rows, and `times` has 2: one row a key"
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build([{"name": "a", "position": {1, 2, 3}}])
    assert e.value.path == "object[0].position" and "found a set" in e.value.message
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build([{"name": "a", "mesh": "cube", "speed": 2**70}])
    assert e.value.path == "object[0].speed" and "beyond 64 bits" in e.value.message
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build(["cube"])
    assert e.value.path == "object[0]"


def test_a_mesh_file_outside_the_base_directory_needs_allow_read(tmp_path):
    vertices, triangles = tetrahedron()
    (tmp_path / "meshes").mkdir()
    lines = ["OFF", "4 4 0"] + ["%r %r %r" % tuple(v) for v in vertices] + ["3 %d %d %d" % tuple(t) for t in triangles]
    (tmp_path / "meshes" / "tetra.off").write_text("\n".join(lines) + "\n")
    (tmp_path / "scenes").mkdir()
    objects = [{"name": "t", "mesh": "../meshes/tetra.off"}]
    with pytest.raises(versor.SceneError) as e:
        versor.Scene.build(objects, base_directory=tmp_path / "scenes")
    assert e.value.path == "object[0].mesh"
    scene = versor.Scene.build(objects, base_directory=tmp_path / "scenes", allow_read=[tmp_path / "meshes"])
    assert scene.objects == ["t"]
