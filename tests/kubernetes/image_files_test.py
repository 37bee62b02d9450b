#!/usr/bin/python3
"""The container image of deploy/kubernetes/Containerfile, assembled without a container.

No container runtime runs on versor's machines, so this test builds the
image's file list the way the runtime stage does: every `COPY --from=build`
line of the Containerfile copies that file of this build (the build stage's
/build is this build folder) into a scratch root. Then:

- every ELF file copied, and what each loads (ldd, resolved against this
  machine), must come from a package the runtime stage installs (its apt-get
  install line) or from the base image, with what apt brings along (the
  packages' Depends, followed through dpkg's database): so a library the
  plugin links but the image lacks fails here;
- the libraries versor opens with dlopen (the GL backend's, which ldd cannot
  see) likewise, for the backend the image has;
- every plugin this build has in lib/versor/ is copied, and the build stage
  builds what is copied (its --target list, and not VERSOR_WITH_OIIO=OFF);
- the copied command renders a PNG frame (drawn by versor itself) and a TIFF
  frame (written by the image plugin) from the scratch root alone, and the
  same root with the plugin taken out fails the TIFF with exit 3, as an image
  without its plugin would.

usage: image_files_test.py CONTAINERFILE BUILD_DIR SCRATCH
"""
import pathlib
import re
import shutil
import subprocess
import sys

# debian:12-slim: the packages of priority required (Essential among them)
# and apt, with what they depend on.
BASE = ["apt"]
# The libraries versor opens with dlopen (renderer/src/*_context.cpp), by backend.
DLOPENED = {"osmesa": ["libOSMesa.so.8"], "egl": ["libEGL.so.1", "libEGL_mesa.so.0"]}


def fail(message):
    print("image files test: FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def instructions(text):
    """The Containerfile's instructions, continuation lines joined, comments dropped."""
    joined = re.sub(r"\\\n", " ", text)
    return [line.strip() for line in joined.splitlines() if line.strip() and not line.lstrip().startswith("#")]


def runtime_stage(text):
    stages, current = [], None
    for line in instructions(text):
        if line.upper().startswith("FROM "):
            current = {"from": line.split()[1], "lines": []}
            stages.append(current)
        elif current is not None:
            current["lines"].append(line)
    if len(stages) != 2 or "AS build" not in text:
        fail("expected two stages, a build stage named build and the runtime stage")
    return stages


def installed_packages():
    """Every installed package with its Depends and Pre-Depends (names only) and priority."""
    out = subprocess.run(["dpkg-query", "-W", "-f", "${Package}\t${Priority}\t${Depends}, ${Pre-Depends}\n"],
                         capture_output=True, text=True, check=True).stdout
    packages = {}
    for line in out.splitlines():
        name, priority, depends = line.split("\t")
        alternatives = [[re.sub(r"[ (:].*", "", a.strip()) for a in d.split("|") if a.strip()]
                        for d in depends.split(",") if d.strip()]
        packages[name] = (priority, alternatives)
    return packages


def closure(roots, packages):
    """The packages apt installs for `roots`: each with its Depends, the first installed alternative of each."""
    seen, todo = set(), list(roots)
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        if name not in packages:
            fail(f"the package {name} is not installed on this machine, so its files cannot be checked")
        seen.add(name)
        for alternatives in packages[name][1]:
            present = [a for a in alternatives if a in packages]
            if present:
                todo.append(present[0])
    return seen


def file_owners():
    """Every file dpkg installed, by path, with its package (dpkg's own lists, read once)."""
    owners = {}
    for listing in pathlib.Path("/var/lib/dpkg/info").glob("*.list"):
        package = listing.stem.split(":")[0]
        for line in listing.read_text(errors="replace").splitlines():
            owners[line] = package
    return owners


def owner(path, owners):
    """The package that holds `path`, under any of its names (/lib is /usr/lib; symlinks)."""
    for candidate in (str(path), str(pathlib.Path(path).resolve())):
        for name in (candidate, re.sub(r"^/usr/lib/", "/lib/", candidate), re.sub(r"^/lib/", "/usr/lib/", candidate)):
            if name in owners:
                return owners[name]
    return None


SANITIZER_RUNTIME = re.compile(r"lib(asan|ubsan|lsan|tsan)\.so")


def loaded_libraries(elf):
    done = subprocess.run(["ldd", str(elf)], capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"ldd {elf}: {done.stderr}")
    found = []
    for line in done.stdout.splitlines():
        if "not found" in line:
            fail(f"{elf} loads {line.split()[0]}, which is nowhere")
        m = re.search(r"=> (/\S+)", line) or re.match(r"\s*(/\S+)", line)
        if m:
            found.append(m.group(1))
    return found


def library_path(soname):
    out = subprocess.run(["/sbin/ldconfig", "-p"], capture_output=True, text=True, check=True).stdout
    m = re.search(r"^\s*" + re.escape(soname) + r" \(libc6,x86-64\) => (\S+)$", out, re.M)
    return m.group(1) if m else None


def render(versor, out, pattern):
    return subprocess.run([str(versor), "render", "--demo", "--frame", "0", "--size", "32x24", "-q",
                           "-o", str(out), "--pattern", pattern], capture_output=True, text=True)


def main():
    containerfile, build, scratch = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
    build_stage, stage = runtime_stage(containerfile.read_text())
    # What the build stage builds: the files copied below must be among its targets' outputs.
    build_runs = " ".join(build_stage["lines"])
    targets = re.findall(r"--target((?:\s+[\w-]+)+)", build_runs)
    targets = targets[0].split() if targets else []
    if "VERSOR_WITH_OIIO=OFF" in build_runs:
        fail("the build stage builds without the image plugin (VERSOR_WITH_OIIO=OFF)")
    made_by = {"versor": "versor", "versor-imaging.so": "versor_imaging_plugin"}
    if not stage["from"].startswith("debian:12"):
        fail(f"the runtime stage is {stage['from']}, not Debian 12")
    runs = " ".join(line for line in stage["lines"] if line.upper().startswith("RUN "))
    m = re.search(r"apt-get install -y --no-install-recommends ([^&]*)", runs)
    if not m:
        fail("the runtime stage has no apt-get install -y --no-install-recommends line")
    wanted = m.group(1).split()
    copies = [line.split()[2:] for line in stage["lines"] if line.upper().startswith("COPY --FROM=BUILD ")]
    if not copies or any(len(c) != 2 for c in copies):
        fail(f"expected COPY --from=build SOURCE DESTINATION lines, found {copies}")

    root = scratch / "root"
    shutil.rmtree(scratch, ignore_errors=True)
    root.mkdir(parents=True)
    copied = []
    for source, destination in copies:
        if not source.startswith("/build/"):
            fail(f"COPY {source}: the build stage builds in /build")
        local = build / source[len("/build/"):]
        if made_by.get(local.name) not in targets:
            fail(f"COPY {source}: the build stage's --target {' '.join(targets)} does not build it")
        if not local.is_file():
            fail(f"COPY {source}: this build has no {local}")
        target = root / destination.lstrip("/")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(local, target)
        copied.append(target)
    versor = root / "usr/local/bin/versor"
    if versor not in copied:
        fail("the image does not copy the command to /usr/local/bin/versor")
    # Every plugin of this build, where the command looks for it (../lib/versor/ from its folder).
    for plugin in sorted((build / "lib/versor").glob("*.so")):
        if not (versor.parent.parent / "lib/versor" / plugin.name).is_file():
            fail(f"the image lacks the plugin {plugin.name} at /usr/local/lib/versor/")

    packages = installed_packages()
    base = [name for name, (priority, _) in packages.items() if priority == "required"] + BASE
    available = closure(wanted + base, packages)
    needed = {}
    for elf in copied:
        for library in loaded_libraries(elf):
            # A sanitizer build (make sanitize) links the sanitizers' runtimes,
            # which the image's Release build does not: they are no part of it.
            if SANITIZER_RUNTIME.match(pathlib.Path(library).name):
                continue
            needed.setdefault(library, elf.name)
    backends = [b for b in DLOPENED if any(p in wanted for p in {"osmesa": ["libosmesa6"], "egl": ["libegl1"]}[b])]
    if not backends:
        fail("the image installs no GL backend's library (libosmesa6, libegl1)")
    for backend in backends:
        for soname in DLOPENED[backend]:
            path = library_path(soname)
            if path is None:
                fail(f"{soname} ({backend}) is not on this machine")
            needed.setdefault(path, f"versor's {backend} backend (dlopen)")
    owners = file_owners()
    missing = []
    for library, user in sorted(needed.items()):
        package = owner(library, owners)
        if package is None:
            missing.append(f"{library} (for {user}, in no package)")
        elif package not in available:
            missing.append(f"{library} (for {user}) from {package}")
    if missing:
        fail("the image lacks what its files load; add to the runtime stage's apt-get install: " + "; ".join(missing))

    png = render(versor, scratch / "png", "frame_####.png")
    if png.returncode != 0 or not (scratch / "png/frame_0000.png").is_file():
        fail(f"the image's versor cannot render a PNG frame: exit {png.returncode}: {png.stderr}")
    tif = render(versor, scratch / "tif", "frame_####.tif")
    if tif.returncode != 0 or (scratch / "tif/frame_0000.tif").read_bytes()[:4] not in (b"II*\0", b"MM\0*"):
        fail(f"the image's versor cannot write a TIFF frame (its plugin): exit {tif.returncode}: {tif.stderr}")
    # The test's own proof: the same root without its plugin fails the TIFF with exit 3.
    for plugin in (root / "usr/local/lib/versor").glob("*.so"):
        plugin.unlink()
    without = render(versor, scratch / "without", "frame_####.tif")
    if without.returncode != 3 or "versor-imaging.so" not in without.stderr:
        fail(f"without its plugin the image's versor should fail a TIFF with exit 3 naming it: "
             f"exit {without.returncode}: {without.stderr}")
    print(f"image files test: {len(copied)} files, {len(needed)} libraries from {len(wanted)} packages and the base; "
          "PNG and TIFF frames rendered")


main()
