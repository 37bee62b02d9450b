#!/usr/bin/env python3
"""Frame conventions and following cameras against numpy.

For every frame/body pair, a scene with TOML keys (position + rotation), a
pivot and an orient is sampled with `versor sample`; each world matrix is
recomputed here from the axis names alone (versor's world: +X east, +Y up,
-Z north; its model axes: +X forward, +Y up, +Z right), never from versor's
tables, and compared to 1e-12. Then a data file in NED/FRD with microsecond
times, and the camera poses `versor sample --camera-pose` prints for a camera that
rides with an object, one that chases its position, and one that looks at it.

usage: frames_test.py VERSOR_CLI WORK_DIR
"""
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

VERSOR, WORK = sys.argv[1], sys.argv[2]
os.makedirs(WORK, exist_ok=True)
TOL = 1e-12
failures = []
checked = []

EAST, UP, NORTH = np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, -1.0])
WORLD_AXES = {  # the data frame's x, y, z in versor's world
    "ned": (NORTH, EAST, -UP),
    "enu": (EAST, NORTH, UP),
    "nwu": (NORTH, -EAST, UP),
    "y-up": (EAST, UP, -NORTH),
    "z-up": (EAST, NORTH, UP),
}
FORWARD, MODEL_UP, RIGHT = np.eye(3)  # versor's model axes
BODY_AXES = {  # the body's (x, y, z) as model axes: B maps model -> body, so B^T = this
    "frd": (FORWARD, RIGHT, -MODEL_UP),
    "flu": (FORWARD, -RIGHT, MODEL_UP),
}


def world_of(frame):
    return np.column_stack(WORLD_AXES[frame])


def body_of(body):
    if body is None:
        return np.eye(3)
    return np.column_stack(BODY_AXES[body]).T  # orthonormal: the inverse of body->model


def rot(wxyz):
    w, x, y, z = np.asarray(wxyz, float) / np.linalg.norm(wxyz)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def axis_angle(axis, degrees):
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    h = math.radians(degrees) / 2
    return np.concatenate([[math.cos(h)], math.sin(h) * a])


def slerp(a, b, s):
    a, b = np.asarray(a, float), np.asarray(b, float)
    a, b = a / np.linalg.norm(a), b / np.linalg.norm(b)
    if a @ b < 0:
        b = -b
    theta = math.acos(min(1.0, a @ b))
    if theta == 0:
        return a
    return (math.sin((1 - s) * theta) * a + math.sin(s * theta) * b) / math.sin(theta)


def check(name, got, want, tol=TOL):
    got, want = np.asarray(got, float), np.asarray(want, float)
    checked.append(name)
    err = float(np.max(np.abs(got - want)))
    if not err <= tol:
        failures.append(f"{name}: largest difference {err:g}\n  versor {got.tolist()}\n  numpy  {want.tolist()}")


def run(*args):
    r = subprocess.run([VERSOR, *args], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"versor {' '.join(args)} exited {r.returncode}:\n{r.stderr}")
    return r.stdout


def det_and_orthonormal(name, m):
    check(name + " det", np.linalg.det(m), 1.0)
    check(name + " orthonormal", m.T @ m, np.eye(3))


# --- Each frame/body pair -----------------------------------------------------
Q0, Q1 = axis_angle([1, 2, 3], 40), axis_angle([-2, 1, 0.5], 75)
P0, P1 = np.array([1.0, 2.0, 3.0]), np.array([-4.0, 0.5, 2.0])
PIVOT = np.array([0.1, 0.2, 0.3])
ORIENT = axis_angle([0, 0, 1], 30)
SCALE = np.array([1.0, 2.0, 0.5])


def expected_world(frame, body, q, p):
    w, b = world_of(frame), body_of(body)
    m = np.eye(4)
    m[:3, :3] = w @ rot(q) @ b @ rot(ORIENT) @ np.diag(SCALE)
    # The mesh's pivot point stays where W B puts it, moved by W p.
    m[:3, 3] = w @ p + w @ b @ PIVOT - m[:3, :3] @ PIVOT
    return m


for frame in WORLD_AXES:
    det_and_orthonormal("W " + frame, world_of(frame))
    for body in (None, "frd", "flu"):
        det_and_orthonormal(f"B {body}", body_of(body))
        # The scene default for the first half of the pairs, the object's own key for the rest.
        on_scene = body != "flu"
        fields = f'frame = "{frame}"\n' + (f'body = "{body}"\n' if body else "")
        scene = os.path.join(WORK, f"pair-{frame}-{body}.toml")
        with open(scene, "w") as f:
            f.write("[output]\nsize = [64, 48]\nfps = 4\nduration = 1\n\n")
            if on_scene:
                f.write("[scene]\n" + fields + "\n")
            f.write('[[object]]\nname = "v"\nmesh = "cube"\n')
            if not on_scene:
                f.write(fields)
            f.write(f"pivot = {PIVOT.tolist()}\nscale = {SCALE.tolist()}\norient = {{ axis = [0, 0, 1], angle = 30 }}\n")
            for t, q, p in ((0, Q0, P0), (1, Q1, P1)):
                f.write(f"[[object.keys]]\ntime = {t}\nwxyz = {list(map(float, q))}\nposition = {p.tolist()}\n")
        rows = [json.loads(line) for line in run("sample", scene).splitlines()]
        for r in rows:
            s = r["time"]
            q, p = slerp(Q0, Q1, s), P0 + s * (P1 - P0)
            want = expected_world(frame, body, q, p)
            got = np.array(r["world"]).reshape(4, 4).T  # column-major
            check(f"{frame}/{body} t={s} world", got, want)
            check(f"{frame}/{body} t={s} position", r["position"], want[:3, 3])

# The upright promise: with NED/FRD and the identity attitude, the model's
# forward points north, its up up; 90 deg of yaw (about down) turns it east.
scene = os.path.join(WORK, "upright.toml")
with open(scene, "w") as f:
    f.write('[scene]\nframe = "ned"\nbody = "frd"\n[[object]]\nname = "v"\nmesh = "arrow"\n'
            '[[object.keys]]\ntime = 0\nwxyz = [1, 0, 0, 0]\n[[object.keys]]\ntime = 1\naxis = [0, 0, 1]\nangle = 90\n'
            "[output]\nfps = 1\nsize = [64, 48]\n")
rows = [json.loads(line) for line in run("sample", scene).splitlines()]
for r, forward in zip(rows, (NORTH, EAST)):
    m = np.array(r["world"]).reshape(4, 4).T[:3, :3]
    check(f"upright t={r['time']} forward", m @ FORWARD, forward)
    check(f"upright t={r['time']} up", m @ MODEL_UP, UP)

# --- A data file: NED positions, FRD attitude, microseconds ---------------------
log = os.path.join(WORK, "log.csv")
samples = [(0, axis_angle([0, 0, 1], 0), [0.0, 0.0, -10.0]),
           (500000, axis_angle([0.2, 0.1, 1], 50), [5.0, 2.0, -12.0]),
           (1000000, axis_angle([0.3, -0.2, 1], 120), [8.0, 6.0, -11.0])]
with open(log, "w") as f:
    f.write("timestamp,q0,q1,q2,q3,x,y,z\n")
    for t, q, p in samples:
        f.write(",".join(map(repr, [t, *map(float, q), *p])) + "\n")
scene = os.path.join(WORK, "log.toml")
with open(scene, "w") as f:
    f.write('[output]\nsize = [64, 48]\nfps = 4\n\n[scene]\nframe = "ned"\nbody = "frd"\n\n'
            '[[object]]\nname = "drone"\nmesh = "arrow"\n'
            'keys = { file = "log.csv", time = "timestamp", time_unit = "us", wxyz = ["q0", "q1", "q2", "q3"], position = ["x", "y", "z"] }\n\n'
            '[[object]]\nname = "pad"\nmesh = "cube"\nposition = [0, 0, 1]\n\n'
            '[camera]\nparent = "drone"\nposition = [-6, 2, 1]\ntarget = [1, 0, 0]\nup = [0, 1, 0]\n')
rows = [json.loads(line) for line in run("sample", scene).splitlines()]
drone = [r for r in rows if r["object"] == "drone"]
for r in drone:
    s = r["time"] / 0.5
    k = min(int(s), 1)
    q = slerp(samples[k][1], samples[k + 1][1], s - k)
    p = np.array(samples[k][2]) + (s - k) * (np.array(samples[k + 1][2]) - np.array(samples[k][2]))
    m = np.eye(4)
    m[:3, :3] = world_of("ned") @ rot(q) @ body_of("frd")
    m[:3, 3] = world_of("ned") @ p
    check(f"log t={r['time']} world", np.array(r["world"]).reshape(4, 4).T, m)
pad = [r for r in rows if r["object"] == "pad"][0]
check("pad sits 1 m below the origin (NED z = +1 is down)", pad["position"], -UP)


def look_at(eye, target, up):
    f = (target - eye) / np.linalg.norm(target - eye)
    s = np.cross(f, up)
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    v = np.eye(4)
    v[0, :3], v[1, :3], v[2, :3] = s, u, -f
    v[:3, 3] = -v[:3, :3] @ eye
    return v


def camera_rows(scene_text, name, fmt="jsonl"):
    path = os.path.join(WORK, name)
    with open(path, "w") as f:
        f.write(scene_text)
    out = run("sample", path, "--camera-pose", "--format", fmt)
    if fmt == "csv":
        return list(csv.DictReader(out.splitlines()))
    return [json.loads(line)["camera"] | {"time": json.loads(line)["time"]} for line in out.splitlines()]


base_text = open(scene).read().split("[camera]")[0]
drone_world = {r["time"]: np.array(r["world"]).reshape(4, 4).T for r in drone}
cases = {
    "rides": ('[camera]\nparent = "drone"\nposition = [-6, 2, 1]\ntarget = [1, 0, 0]\nup = [0, 1, 0]\n',
              lambda m: (m[:3, :3] @ [-6, 2, 1] + m[:3, 3], m[:3, :3] @ [1, 0, 0] + m[:3, 3], m[:3, :3] @ [0, 1, 0])),
    # A chase camera's offsets are in the scene's NED axes: 6 m south, 2 m east, 1 m down; up unwritten is up.
    "chases": ('[camera]\nparent = "drone"\nfollow = "position"\nposition = [-6, 2, 1]\ntarget = [0, 0, 0]\n',
               lambda m: (world_of("ned") @ [-6, 2, 1] + m[:3, 3], m[:3, 3], UP)),
    # A fixed camera in the scene's NED axes: 20 m south, 5 m up, looking at the drone's nose.
    "looks": ('[camera]\nposition = [-20, 0, -5]\ntarget = "drone"\ntarget_point = [1, 0, 0]\nup = [0, 0, -1]\n',
              lambda m: (world_of("ned") @ [-20, 0, -5], m[:3, :3] @ [1, 0, 0] + m[:3, 3], UP)),
}
for name, (text, pose) in cases.items():
    for fmt in ("jsonl", "csv"):
        for r in camera_rows(base_text + text, f"camera-{name}.toml", fmt):
            if fmt == "csv":
                t = float(r["time"])
                got = [[float(r[c + a]) for a in "xyz"] for c in "ptu"]
                view = np.array([float(r[f"v{i}{j}"]) for j in range(4) for i in range(4)]).reshape(4, 4).T
            else:
                t = r["time"]
                got = [r["position"], r["target"], r["up"]]
                view = np.array(r["view"]).reshape(4, 4).T
            eye, target, up = pose(drone_world[t])
            for label, g, w in zip(("position", "target", "up"), got, (eye, target, up)):
                check(f"camera {name} {fmt} t={t} {label}", g, w)
            check(f"camera {name} {fmt} t={t} view", view, look_at(np.asarray(eye, float), np.asarray(target, float), np.asarray(up, float)), 1e-9)

# --- Automatic framing holds the whole path of a moving object -----------------
# The automatic camera looks at the bounds' centre from the distance at which a
# sphere of radius r spans fit (0.9) of the narrower field of view (40 deg
# vertical, 64x48 frames): r = d sin(atan(0.9 tan(20 deg))). Every position the
# drone takes, and its arrow (1 unit long from its origin), lies within it.
auto = camera_rows(base_text, "camera-auto.toml")
eye, target = np.array(auto[0]["position"]), np.array(auto[0]["target"])
radius = np.linalg.norm(eye - target) * math.sin(math.atan(0.9 * math.tan(math.radians(20))))
for r in auto[1:]:
    check("automatic camera stays put", [r["position"], r["target"]], [eye, target])
dense = [json.loads(line) for line in run("sample", os.path.join(WORK, "camera-auto.toml"), "--fps", "200").splitlines()]
far = max(np.linalg.norm(np.array(r["position"]) - target) + 1.0 for r in dense if r["object"] == "drone")
if not far <= radius:
    failures.append(f"the drone reaches {far} from the automatic camera's target, outside its sphere of {radius}")

# --- A glTF camera on an animated node follows it, as parent + follow = "pose" -----
import base64
import struct

times, moves = [0.0, 1.0], [(0.0, 1.0, 6.0), (3.0, 1.0, 4.0)]
half = math.sqrt(0.5)
turns = [(0.0, 0.0, 0.0, 1.0), (0.0, half, 0.0, half)]  # xyzw: identity, then 90 deg about +Y
blob = struct.pack("<2f", *times) + struct.pack("<6f", *sum(moves, ())) + struct.pack("<8f", *sum(turns, ()))
gltf = {
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0, 1]}],
    "nodes": [{"name": "rig", "camera": 0}, {"name": "box", "mesh": 0}],
    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 3}}]}],
    "buffers": [{"byteLength": len(blob) + 36, "uri": "data:application/octet-stream;base64," +
                 base64.b64encode(blob + struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0)).decode()}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 8}, {"buffer": 0, "byteOffset": 8, "byteLength": 24},
                    {"buffer": 0, "byteOffset": 32, "byteLength": 32}, {"buffer": 0, "byteOffset": 64, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0.0], "max": [1.0]},
                  {"bufferView": 1, "componentType": 5126, "count": 2, "type": "VEC3"},
                  {"bufferView": 2, "componentType": 5126, "count": 2, "type": "VEC4"},
                  {"bufferView": 3, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}],
    "animations": [{"samplers": [{"input": 0, "output": 1}, {"input": 0, "output": 2}],
                    "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}},
                                 {"sampler": 1, "target": {"node": 0, "path": "rotation"}}]}],
}
gltf_path = os.path.join(WORK, "camera-rig.gltf")
with open(gltf_path, "w") as f:
    json.dump(gltf, f)
for line in run("sample", gltf_path, "--camera-pose", "--fps", "4").splitlines():
    r = json.loads(line)
    s = r["time"]
    eye = np.array(moves[0]) + s * (np.array(moves[1]) - np.array(moves[0]))
    m = rot(slerp([1, 0, 0, 0], [half, 0, half, 0], s))
    c = r["camera"]
    check(f"glTF camera t={s} position", c["position"], eye, 1e-6)  # float32 keys
    check(f"glTF camera t={s} target", c["target"], eye + m @ [0, 0, -1], 1e-6)
    check(f"glTF camera t={s} up", c["up"], m @ [0, 1, 0], 1e-6)

# --- Bad values name file, line, column and the choices -------------------------------
bad = os.path.join(WORK, "bad.toml")
with open(bad, "w") as f:
    f.write('[scene]\nframe = "nde"\n[[object]]\nname = "a"\nmesh = "cube"\nbody = "fru"\n[camera]\nparent = "b"\n')
r = subprocess.run([VERSOR, "validate", bad], capture_output=True, text=True)
if r.returncode != 2:
    failures.append(f"a bad frame exits {r.returncode}, not 2")
for needle in ('bad.toml:2:9', '"ned"', '"z-up"', 'did you mean "ned"', 'bad.toml:6:8', '"frd"', '"flu"', 'bad.toml:8:10', 'no object is named "b"'):
    if needle not in r.stderr:
        failures.append(f"validate's message lacks {needle!r}:\n{r.stderr}")

if failures:
    print("\n".join(failures))
    print(f"0 passed, {len(failures)} failed")
    sys.exit(1)
# Camera keys that cannot go together, each at its own line and column.
bad = os.path.join(WORK, "bad-camera.toml")
with open(bad, "w") as f:
    f.write('[camera]\nfollow = "position"\ntarget = [1, 2, 3]\ntarget_point = [0, 0, 0]\n'
            '[[object]]\nname = "drone"\nmesh = "cube"\n')
r = subprocess.run([VERSOR, "validate", bad], capture_output=True, text=True)
for needle in ("bad-camera.toml:2:10: error: camera.follow", "give parent = \"name\" too",
               "bad-camera.toml:4:16: error: camera.target_point", 'write target = \"name\" too'):
    if needle not in r.stderr:
        failures.append(f"validate's message lacks {needle!r}:\n{r.stderr}")
with open(bad, "w") as f:
    f.write('[camera]\nfit = 0.8\nparent = "drone"\ntarget = "dron"\n[[object]]\nname = "drone"\nmesh = "cube"\n')
r = subprocess.run([VERSOR, "validate", bad], capture_output=True, text=True)
for needle in ("bad-camera.toml:3:10: error: camera.parent: parent places the camera, but fit asks versor to frame the scene",
               'bad-camera.toml:4:10: error: camera.target: no object is named "dron"; did you mean "drone"?'):
    if needle not in r.stderr:
        failures.append(f"validate's message lacks {needle!r}:\n{r.stderr}")
if r.returncode != 2:
    failures.append(f"a bad camera exits {r.returncode}, not 2")

# Every section ran (a scene that sampled no rows would check nothing).
for prefix, least in (("ned/frd", 10), ("z-up/None", 10), ("upright", 4), ("log", 5), ("camera rides csv", 20),
                      ("camera chases jsonl", 20), ("camera looks", 40), ("glTF camera", 9)):
    if sum(name.startswith(prefix) for name in checked) < least:
        failures.append(f"fewer than {least} checks of {prefix!r} ran")
if failures:
    print("\n".join(failures))
    print(f"0 passed, {len(failures)} failed")
    sys.exit(1)
print(f"frame conventions and camera poses agree with numpy: {len(checked)} checks")
