#!/usr/bin/python3
"""The Kubernetes Indexed Job of deploy/kubernetes, run without Kubernetes.

No container runtime runs on versor's machines, so this test does what the
Job controller would: it reads the Job's command from the YAML, substitutes
each completion index, maps the pod's volumes onto local folders, runs every
index, then verifies the folder and compares it with a one-process render. So
the recipe cannot rot silently: a renamed option, a wrong shard count or a
broken mount path fails here.

usage: indexed_job_test.py VERSOR JOB_YAML SCENE SCRATCH
"""
import json
import pathlib
import re
import shutil
import subprocess
import sys


def fail(message):
    print("kubernetes test: FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def field(text, name):
    """The scalar `name: value` of the Job's spec (the YAML has each once)."""
    found = re.findall(r"^\s*" + re.escape(name) + r":\s*(\S+)\s*$", text, re.M)
    if len(found) != 1:
        fail(f"expected one '{name}:' in the Job, found {len(found)}")
    return found[0]


def main():
    versor, job_yaml, scene, scratch = sys.argv[1:5]
    text = pathlib.Path(job_yaml).read_text()
    if field(text, "kind") != "Job" or field(text, "completionMode") != "Indexed":
        fail("not an Indexed Job")
    completions = int(field(text, "completions"))
    if int(field(text, "parallelism")) != completions:
        fail("parallelism and completions differ")
    int(field(text, "backoffLimitPerIndex"))
    if "batch.kubernetes.io/job-completion-index" not in text:
        fail("JOB_COMPLETION_INDEX does not come from the completion index")
    # The container's command, a flow sequence (valid JSON) on one line.
    commands = re.findall(r"^\s*command:\s*(\[.*\])\s*$", text, re.M)
    if len(commands) != 1:
        fail("expected one 'command: [...]' line")
    command = json.loads(commands[0])
    mounts = dict(re.findall(r"-\s*name:\s*(\S+)\s*\n\s*mountPath:\s*(\S+)", text))
    if set(mounts) != {"shared", "scenes"}:
        fail(f"expected the volumes shared and scenes, found {sorted(mounts)}")

    root = pathlib.Path(scratch)
    shutil.rmtree(root, ignore_errors=True)
    local = {"shared": root / "shared", "scenes": root / "scenes"}
    for folder in local.values():
        folder.mkdir(parents=True)
    shutil.copy(scene, local["scenes"] / "scene.toml")  # as the ConfigMap holds it

    def localize(argument, index):
        argument = argument.replace("$(JOB_COMPLETION_INDEX)", str(index))
        for name, mount in mounts.items():
            if argument == mount or argument.startswith(mount + "/"):
                argument = str(local[name]) + argument[len(mount):]
        return argument

    def value_after(option):
        if option not in command[:-1]:
            fail(f"the command has no {option} VALUE")
        return command[command.index(option) + 1]

    if command[0] != "versor":
        fail(f"the command runs {command[0]}, not versor")
    shard = value_after("--shard")
    if shard != f"$(JOB_COMPLETION_INDEX)/{completions}":
        fail(f"--shard {shard} does not split into the Job's {completions} completions")
    out = localize(value_after("-o"), 0)
    for index in range(completions):
        pod = [versor] + [localize(a, index) for a in command[1:]] + ["--size", "64x48", "--frames", "0-30:3"]
        done = subprocess.run(pod, capture_output=True, text=True)
        if done.returncode != 0:
            fail(f"index {index}: {' '.join(pod)} exited {done.returncode}: {done.stderr}")

    scene_here = str(local["scenes"] / "scene.toml")
    verify = subprocess.run([versor, "verify", out, "--scene", scene_here], capture_output=True, text=True)
    if verify.returncode != 0:
        fail(f"versor verify exited {verify.returncode}: {verify.stdout}{verify.stderr}")
    whole = root / "whole"
    one = subprocess.run([versor, "render", scene_here, "-o", str(whole), "-q", "--size", "64x48", "--frames", "0-30:3"])
    if one.returncode != 0:
        fail("the one-process render failed")
    expected = sorted(p.name for p in whole.glob("frame_*.png"))
    found = sorted(p.name for p in pathlib.Path(out).glob("frame_*.png"))
    if len(expected) != 11 or found != expected:
        fail(f"the pods made {found}, one process {expected}")
    for name in expected:
        if (whole / name).read_bytes() != (pathlib.Path(out) / name).read_bytes():
            fail(f"{name} differs from the one-process render")
    manifests = sorted(p.name for p in pathlib.Path(out).glob("versor-manifest-*.json"))
    if manifests != [f"versor-manifest-{k}-of-{completions}.json" for k in range(completions)]:
        fail(f"expected one manifest an index, found {manifests}")
    print(f"kubernetes test: {completions} indexes, {len(expected)} frames, verified and identical to one process")


main()
