#!/usr/bin/python3
"""The GitHub Action of action.yml, run without GitHub.

No runner runs on versor's machines, so this test does what the runner would
for a composite action: it reads the steps from action.yml (python3-yaml),
expands the ${{ }} expressions it uses (inputs with their defaults, github.*,
runner.temp, steps.*.outputs.*), evaluates each step's `if:`, and runs every
shell step with bash as the runner does (GITHUB_OUTPUT, GITHUB_PATH,
GITHUB_STEP_SUMMARY, GITHUB_ACTIONS=true) in a small repository of scenes and
goldens made here. The `uses:` step (actions/upload-artifact) is stubbed: it
records what it would upload. apt-get is stubbed too: it unpacks the .deb it is
asked to install into a scratch root whose usr/bin is on the PATH, so the
install step really fetches (a file:// URL, through curl) and installs a
package of this build's versor and its plugin.

Three runs: every scene passes (every step exits 0, no annotation); one scene
moved and one does not load (annotations on both files, the bad one at the
line of its error; summary, report and the job's exit status 2, bad input
outranking differences); a release install at a tag, which downloads that
release's asset; a build of the action's source (cmake stubbed); and a
release install with no version to take.

usage: action_test.py ACTION_YML VERSOR SCRATCH
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

import yaml


def fail(message):
    print("action test: FAILED: " + message, file=sys.stderr)
    sys.exit(1)


SCENE = """# A small scene of the temporary repository.
[output]
size = [64, 48]
fps = 10
duration = 1.0

[[object]]
name = "arrow"
mesh = "arrow"
color = COLOR

[[object.keys]]
time = 0.0
axis = [0, 1, 0]
angle = 0

[[object.keys]]
time = 1.0
axis = [0, 1, 0]
angle = ANGLE

[check]
frames = "0,5,9"
"""


def scene(color="[0.9, 0.3, 0.2]", angle="90"):
    return SCENE.replace("COLOR", color).replace("ANGLE", angle)


class Runner:
    """One job running the action once, as a GitHub runner runs a composite action."""

    def __init__(self, action, action_path, workspace, temp, inputs, github, base_path):
        self.action, self.workspace, self.temp = action, workspace, temp
        self.inputs = {name: str(spec.get("default", "")) for name, spec in action["inputs"].items()}
        for name, value in inputs.items():
            if name not in self.inputs:
                fail(f"the test passes an input '{name}' the action does not declare")
            self.inputs[name] = value
        self.github = {"action_path": str(action_path), **github}
        self.outputs = {}
        self.path = base_path
        self.summary = temp / "step-summary.md"
        self.github_path = temp / "github-path"
        self.uploads = []
        self.log = []  # (step name, exit status, stdout)
        temp.mkdir(parents=True, exist_ok=True)
        self.summary.write_text("")
        self.github_path.write_text("")

    def value(self, expression):
        expression = expression.strip()
        parts = expression.split(".")
        if parts[0] == "inputs" and len(parts) == 2 and parts[1] in self.inputs:
            return self.inputs[parts[1]]
        if parts[0] == "github" and len(parts) == 2 and parts[1] in self.github:
            return self.github[parts[1]]
        if expression == "runner.temp":
            return str(self.temp)
        if parts[0] == "steps" and len(parts) == 4 and parts[2] == "outputs":
            return self.outputs.get(parts[1], {}).get(parts[3], "")
        fail(f"action.yml uses the expression '{expression}', which this test does not know")

    def expand(self, text):
        return re.sub(r"\$\{\{(.*?)\}\}", lambda m: self.value(m.group(1)), str(text))

    def condition(self, text):
        """The `if:` forms action.yml uses: always(), X != '', X == 'v', joined by &&."""
        result = True
        for term in str(text).split("&&"):
            term = term.strip()
            if term == "always()":
                continue
            m = re.fullmatch(r"([\w.-]+)\s*(==|!=)\s*'([^']*)'", term)
            if not m:
                fail(f"an if: term this test cannot read: {term}")
            equal = self.value(m.group(1)) == m.group(3)
            result = result and (equal if m.group(2) == "==" else not equal)
        return result

    def run(self):
        """Every step in order; the status of the job (the first failing step's)."""
        status = 0
        for step in self.action["runs"]["steps"]:
            name = step.get("name", step.get("uses", "?"))
            # A step without if: runs only while every step before it passed; always() runs anyway.
            if "if" in step:
                if not self.condition(step["if"]):
                    self.log.append((name, None, ""))
                    continue
            elif status != 0:
                self.log.append((name, None, ""))
                continue
            if "uses" in step:
                code = self.uses(step)
            else:
                code = self.shell(step)
            if code != 0 and status == 0:
                status = code
        return status

    def uses(self, step):
        if not step["uses"].startswith("actions/upload-artifact@"):
            fail(f"a uses: step this test has no stub for: {step['uses']}")
        given = {k: self.expand(v) for k, v in step.get("with", {}).items()}
        self.uploads.append(given)
        self.log.append((step["name"], 0, ""))
        return 0

    def shell(self, step):
        if step.get("shell") != "bash":
            fail(f"step '{step['name']}' does not say shell: bash (a composite action's run step must)")
        if "${{" in step["run"]:
            fail(f"step '{step['name']}' pastes an expression into its script; inputs go through env")
        output = self.temp / f"output-{len(self.log)}"
        output.write_text("")
        env = {
            "PATH": self.path, "HOME": str(self.temp), "LANG": "C.UTF-8",
            "GITHUB_ACTIONS": "true", "CI": "true", "GITHUB_WORKSPACE": str(self.workspace),
            "GITHUB_ACTION_PATH": self.github["action_path"], "GITHUB_OUTPUT": str(output),
            "GITHUB_PATH": str(self.github_path), "GITHUB_STEP_SUMMARY": str(self.summary),
            "RUNNER_TEMP": str(self.temp), "STUB_LOG": str(self.temp / "apt-get.log"),
            "FAKE_ROOT": str(self.temp / "fake-root"),
        }
        for stub in ("DEB", "VERSOR_REAL"):  # for the curl and cmake stubs
            if stub in os.environ:
                env[stub] = os.environ[stub]
        for backend in ("VERSOR_BACKEND",):  # the machine's choice of GL backend, as a job's env would carry it
            if backend in os.environ:
                env[backend] = os.environ[backend]
        env.update({k: self.expand(v) for k, v in step.get("env", {}).items()})
        script = self.temp / f"step-{len(self.log)}.sh"
        script.write_text(step["run"])
        done = subprocess.run(["bash", "--noprofile", "--norc", "-eo", "pipefail", str(script)], cwd=self.workspace,
                              env=env, capture_output=True, text=True)
        self.log.append((step["name"], done.returncode, done.stdout + done.stderr))
        if "id" in step:
            values = {}
            for line in output.read_text().splitlines():
                key, _, value = line.partition("=")
                values[key] = value
            self.outputs[step["id"]] = values
        added = [line for line in self.github_path.read_text().splitlines() if line]
        self.github_path.write_text("")
        for folder in added:
            self.path = folder + ":" + self.path
        return done.returncode

    def stdout(self, name):
        return "".join(out for step, _, out in self.log if step == name)

    def statuses(self):
        return [(step, code) for step, code, _ in self.log]


def make_deb(versor, scratch):
    """A .deb of this build's versor and its image plugin, laid out as the release's."""
    version = subprocess.run([versor, "--version"], capture_output=True, text=True, check=True).stdout.split()[1]
    root = scratch / "deb-root"
    shutil.rmtree(root, ignore_errors=True)
    (root / "usr/bin").mkdir(parents=True)
    (root / "usr/lib/versor").mkdir(parents=True)
    (root / "DEBIAN").mkdir()
    shutil.copy(versor, root / "usr/bin/versor")
    plugin = pathlib.Path(versor).resolve().parent.parent / "lib/versor/versor-imaging.so"
    shutil.copy(plugin, root / "usr/lib/versor/versor-imaging.so")
    (root / "DEBIAN/control").write_text(f"Package: versor\nVersion: {version}\nArchitecture: amd64\n"
                                         "Maintainer: versor tests <versor@localhost>\nDescription: versor\n")
    deb = scratch / f"versor_{version}_amd64.deb"
    subprocess.run(["dpkg-deb", "-Znone", "--build", str(root), str(deb)], check=True, capture_output=True)
    return deb


def stub_apt_get(folder):
    folder.mkdir(parents=True)
    stub = folder / "apt-get"
    stub.write_text('#!/bin/sh\n'
                    'echo "apt-get $*" >> "$STUB_LOG"\n'
                    'if [ "$1" = install ]; then\n'
                    '  for a in "$@"; do case "$a" in *.deb) dpkg -x "$a" "$FAKE_ROOT" || exit 100 ;; esac; done\n'
                    'fi\n')
    stub.chmod(0o755)


def main():
    action_yml, versor, scratch = sys.argv[1:4]
    action_yml, scratch = pathlib.Path(action_yml).resolve(), pathlib.Path(scratch).resolve()
    versor = str(pathlib.Path(versor).resolve())
    action = yaml.safe_load(action_yml.read_text())
    if action["runs"]["using"] != "composite":
        fail("the action is not a composite action")
    shutil.rmtree(scratch, ignore_errors=True)
    scratch.mkdir(parents=True)
    deb = make_deb(versor, scratch)
    stubs = scratch / "stubs"
    stub_apt_get(stubs)
    system_path = "/usr/local/bin:/usr/bin:/bin"
    if shutil.which("versor", path=system_path):
        fail("a versor on the system PATH would hide what the action installs")

    # The repository under test: two scenes, their goldens made by this build.
    workspace = scratch / "repo"
    (workspace / "scenes").mkdir(parents=True)
    (workspace / "scenes/steady.toml").write_text(scene())
    (workspace / "scenes/moved.toml").write_text(scene())
    made = subprocess.run([versor, "check", "scenes/", "--golden-root", "tests/golden", "--update", "missing", "-q"],
                          cwd=workspace, capture_output=True, text=True)
    if made.returncode != 0:
        fail(f"making the goldens: {made.stdout}{made.stderr}")

    def job(name, inputs, github=None):
        temp = scratch / name
        fake_root = temp / "fake-root"
        fake_root.mkdir(parents=True)
        github = github or {"action_repository": "versor/versor", "action_ref": "v0.1.0"}
        return Runner(action, action_yml.parent, workspace, temp, inputs, github,
                      f"{stubs}:{fake_root}/usr/bin:{system_path}")

    install = {"deb": deb.as_uri()}
    passing = job("passing", {**install, "artifact-name": "renders"})
    status = passing.run()
    if status != 0 or any(code not in (0,) for _, code in passing.statuses()):
        fail(f"every scene passes, yet the steps exited {passing.statuses()}:\n" +
             "".join(out for _, _, out in passing.log))
    apt = (passing.temp / "apt-get.log").read_text().splitlines()
    if apt != ["apt-get update -q", f"apt-get install -y --no-install-recommends {passing.temp / 'versor.deb'}"]:
        fail(f"the install step ran {apt}")
    if not (passing.temp / "fake-root/usr/bin/versor").is_file():
        fail("the .deb was not installed")
    if "::error" in passing.stdout("versor check"):
        fail(f"an annotation where every scene passes: {passing.stdout('versor check')}")
    summary = passing.summary.read_text()
    for name in ("steady", "moved"):
        if name not in summary:
            fail(f"the job summary does not name the scene {name}: {summary}")
    if passing.uploads != [{"name": "renders", "path": "versor-report", "if-no-files-found": "warn"}]:
        fail(f"the upload step was given {passing.uploads}")
    report = workspace / "versor-report"
    for file in ("index.html", "junit.xml", "summary.md"):
        if not (report / file).is_file():
            fail(f"the report lacks {file}")
    if (report / "summary.md").read_text() != summary:
        fail("the report's summary.md is not the job summary")

    # One scene moves (another colour) and one does not load (an angle that is text).
    (workspace / "scenes/moved.toml").write_text(scene(color="[0.2, 0.3, 0.9]"))
    broken = scene(angle='"ninety"')
    (workspace / "scenes/broken.toml").write_text(broken)
    broken_line = next(n for n, line in enumerate(broken.splitlines(), 1) if '"ninety"' in line)
    failing = job("failing", install)
    status = failing.run()
    statuses = dict(failing.statuses())
    if status != 2 or statuses.get("Fail when the check failed") != 2 or statuses.get("versor check") != 0:
        fail(f"bad input and a difference: expected the job to fail with 2 at its last step, got {failing.statuses()}")
    if failing.outputs["check"].get("exit-code") != "2":
        fail(f"the exit-code output is {failing.outputs['check']}")
    annotations = sorted(re.findall(r"^::error file=([^,]*),line=(\d+),title=versor check ([^:]*)::", 
                                    failing.stdout("versor check"), re.M))
    expected = sorted([("scenes/broken.toml", str(broken_line), "broken"), ("scenes/moved.toml", "1", "moved")])
    if annotations != expected:
        fail(f"expected the annotations {expected}, found {annotations}:\n{failing.stdout('versor check')}")
    summary = failing.summary.read_text()
    for name in ("steady", "moved", "broken"):
        if name not in summary:
            fail(f"the job summary does not name the scene {name}")
    junit = (report / "junit.xml").read_text()
    if len(re.findall(r"<testcase\b", junit)) < 3 or len(re.findall(r"<(failure|error)\b", junit)) < 2:
        fail("junit.xml does not hold the three scenes with two failing")
    if [u["path"] for u in failing.uploads] != ["versor-report"]:
        fail(f"the failing job uploaded {failing.uploads}: the report must be uploaded when the check fails")

    # install: release with no version input, used at a branch: a clear error, nothing installed.
    (workspace / "scenes/broken.toml").unlink()
    unpinned = job("unpinned", {}, {"action_repository": "versor/versor", "action_ref": "main"})
    status = unpinned.run()
    out = unpinned.stdout("Install versor")
    if status != 2 or "::error title=versor action::install: release needs a version" not in out:
        fail(f"install: release at a branch: expected exit 2 and an error naming the version, got {status}: {out}")
    if [step for step, code in unpinned.statuses() if code is not None] != ["Install versor"]:
        fail(f"steps ran after the install failed: {unpinned.statuses()}")
    # install: release at a tag: the release's .deb, by GitHub's download address for a
    # release asset (curl stubbed: it records the address and hands over this build's .deb).
    curl_stubs = scratch / "curl-stub"
    curl_stubs.mkdir()
    (curl_stubs / "curl").write_text('#!/bin/sh\n'
                                     'echo "$*" >> "$STUB_LOG.curl"\n'
                                     'while [ $# -gt 0 ]; do [ "$1" = -o ] && cp "$DEB" "$2"; shift; done\n')
    (curl_stubs / "curl").chmod(0o755)
    tagged = job("tagged", {}, {"action_repository": "someone/versor", "action_ref": "v1.2.3"})
    tagged.path = f"{curl_stubs}:{tagged.path}"
    os.environ["DEB"] = str(deb)
    tagged.run()
    url = "https://github.com/someone/versor/releases/download/v1.2.3/versor_1.2.3_amd64.deb"
    curl = (tagged.temp / "apt-get.log.curl").read_text().split()
    if url not in curl or dict(tagged.statuses()).get("Install versor") != 0:
        fail(f"install: release at v1.2.3: expected {url} downloaded and installed, curl was given {curl}, "
             f"the steps exited {tagged.statuses()}")
    # install: build: the action's own source built (cmake stubbed: it records its
    # arguments and lays this build's command into the folder it is asked to build).
    cmake_stubs = scratch / "cmake-stub"
    cmake_stubs.mkdir()
    (cmake_stubs / "cmake").write_text('#!/bin/sh\n'
                                       'echo "cmake $*" >> "$STUB_LOG.cmake"\n'
                                       'if [ "$1" = --build ]; then mkdir -p "$2/bin" && ln -s "$VERSOR_REAL" "$2/bin/versor"; fi\n')
    (cmake_stubs / "cmake").chmod(0o755)
    os.environ["VERSOR_REAL"] = versor
    built = job("built", {"install": "build"})
    built.path = f"{cmake_stubs}:{built.path}"
    built.run()
    if dict(built.statuses()).get("Install versor") != 0:
        fail(f"install: build: the install step failed: {built.stdout('Install versor')}")
    lists = [action_yml.parent / "scripts/deps" / f"{name}.txt" for name in ("build", "images")]
    packages = [word for path in lists for line in path.read_text().splitlines()
                for word in line.split("#")[0].split()]
    apt = (built.temp / "apt-get.log").read_text().splitlines()
    if apt != ["apt-get update -q", "apt-get install -y --no-install-recommends " + " ".join(packages)]:
        fail(f"install: build: expected apt-get to install build.txt and images.txt, it ran {apt}")
    cmake = (built.temp / "apt-get.log.cmake").read_text().splitlines()
    folder = built.temp / "versor-build"
    if len(cmake) != 2 or not cmake[0].startswith(f"cmake -S {action_yml.parent} -B {folder} ") or \
            not cmake[1].startswith(f"cmake --build {folder} ") or "--target versor versor_imaging_plugin" not in cmake[1]:
        fail(f"install: build: cmake ran {cmake}")
    if "versor check" not in dict(built.statuses()) or dict(built.statuses())["versor check"] != 0:
        fail(f"install: build: the check step did not run with the built versor: {built.statuses()}")
    # A runner that gives no github.action_repository to the steps: a clear error asking for deb:.
    nameless = job("nameless", {"version": "0.1.0"}, {"action_repository": "", "action_ref": ""})
    status = nameless.run()
    out = nameless.stdout("Install versor")
    if status != 2 or "give deb:" not in out:
        fail(f"install: release without the action's repository: expected exit 2 asking for deb:, got {status}: {out}")
    print(f"action test: {len(action['runs']['steps'])} steps; passing, failing (annotations at lines "
          f"{[a[1] for a in annotations]}) and unpinned jobs as expected")


main()
