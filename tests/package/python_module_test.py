"""The installed Python module: `import versor` from an installed tree alone.

Run with PYTHONPATH naming the installed site folder (a staged `cmake
--install`, or the .deb unpacked into a scratch root). It checks that the
package imported is the installed one, that every module and stub of the
source package was installed, that the distribution's metadata is there (with
the pytest11 entry point when the source has the plugin), and that it
renders: render_sequence() writes the bytes the installed `versor render`
writes for the same frame, and render() returns an array of the size the PNG's
own header gives.

usage: PYTHONPATH=SITE python3 python_module_test.py SITE VERSOR SCENE SOURCE_PACKAGE SCRATCH
"""
import importlib.metadata
import pathlib
import shutil
import struct
import subprocess
import sys


def fail(message):
    print("python module test: FAILED: " + message, file=sys.stderr)
    sys.exit(1)


def png_size(data):
    """Width and height from a PNG's IHDR chunk (PNG spec 11.2.2)."""
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        fail("the frame is not a PNG")
    return struct.unpack(">II", data[16:24])


def main():
    site, versor_bin, scene_path, source_package, scratch = (pathlib.Path(a).resolve() for a in sys.argv[1:6])
    import versor  # noqa: E402 (the PYTHONPATH given decides which)

    package = pathlib.Path(versor.__file__).resolve().parent
    if package != site / "versor":
        fail(f"imported {package}, not the installed {site / 'versor'}")
    extension = pathlib.Path(versor._versor.__file__).resolve()
    if extension.parent != package:
        fail(f"the compiled part came from {extension}")
    wanted = sorted(p.name for p in source_package.iterdir() if p.suffix in (".py", ".pyi") or p.name == "py.typed")
    missing = [name for name in wanted if not (package / name).is_file()]
    if missing:
        fail(f"the installed package lacks {missing}")

    distribution = importlib.metadata.distribution("versor")
    if distribution.version != versor.__version__:
        fail(f"the metadata says {distribution.version}, the module {versor.__version__}")
    plugin = [e for e in distribution.entry_points if e.group == "pytest11"]
    if (source_package / "pytest.py").is_file():
        if [(e.name, e.value) for e in plugin] != [("versor.pytest", "versor.pytest")]:
            fail(f"expected the pytest11 entry point versor.pytest = versor.pytest, found {plugin}")
    elif plugin:
        fail(f"a pytest11 entry point {plugin} names a plugin the package lacks")

    shutil.rmtree(scratch, ignore_errors=True)
    cli_out, py_out = scratch / "cli", scratch / "python"
    done = subprocess.run([str(versor_bin), "render", str(scene_path), "--frames", "0", "-q", "-o", str(cli_out)],
                          capture_output=True, text=True)
    if done.returncode != 0:
        fail(f"the installed versor render exited {done.returncode}: {done.stderr}")
    scene = versor.load_scene(str(scene_path))
    written = [pathlib.Path(p) for p in scene.render_sequence(str(py_out), frames=[0])]
    if [p.name for p in written] != ["frame_0000.png"]:
        fail(f"render_sequence wrote {written}")
    expected = (cli_out / "frame_0000.png").read_bytes()
    if written[0].read_bytes() != expected:
        fail("render_sequence's frame 0 differs from the one `versor render` wrote")
    width, height = png_size(expected)
    pixels = scene.render(0)
    if pixels.shape != (height, width, 4) or str(pixels.dtype) != "uint8":
        fail(f"render(0) returned {pixels.shape} {pixels.dtype}, expected ({height}, {width}, 4) uint8")
    if int(pixels[..., :3].max()) == int(pixels[..., :3].min()):
        fail("render(0) returned a frame of one colour")
    print(f"python module test: versor {versor.__version__} from {package} renders {width}x{height}, "
          "the bytes of `versor render`")


main()
