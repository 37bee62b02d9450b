"""Builds versor's Python module for `pip install --no-build-isolation .` (pyproject.toml).

The compiled part, versor._versor, is CMake's target versor_python (python/CMakeLists.txt),
built with the same options as any other build of versor, so setuptools only runs CMake and
copies the module it made; the pure-Python files come from python/versor/ as pyproject.toml
lists them. CMake builds in build-python/ of the source tree (VERSOR_CMAKE_BUILD_DIR picks
another folder; CMAKE_ARGS adds options, -DCMAKE_CXX_COMPILER_LAUNCHER=ccache for one), so a
second install rebuilds only what changed. Needs what any versor build with the module needs:
scripts/deps/build.txt, images.txt and pybind11-dev python3-dev.
"""
import os
import pathlib
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version():
    """project(versor VERSION x.y.z) of CMakeLists.txt, the one place the version is written."""
    m = re.search(r"project\(versor VERSION (\d+\.\d+\.\d+)", (ROOT / "CMakeLists.txt").read_text())
    if not m:
        sys.exit("setup.py: CMakeLists.txt has no project(versor VERSION x.y.z)")
    return m.group(1)


class CMakeBuild(build_ext):
    """Builds each extension as CMake's versor_python target and copies it where setuptools wants it."""

    def build_extension(self, ext):
        build = pathlib.Path(os.environ.get("VERSOR_CMAKE_BUILD_DIR") or ROOT / "build-python").resolve()
        configure = ["cmake", "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                     "-DVERSOR_BUILD_TESTS=OFF", "-DVERSOR_BUILD_BENCH=OFF", "-DVERSOR_INSTALL=OFF",
                     "-DVERSOR_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"]
        configure += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build), "--target", "versor_python", "-j", jobs], check=True)
        target = pathlib.Path(self.get_ext_fullpath(ext.name))
        built = build / "python" / "versor" / target.name
        if not built.is_file():
            sys.exit(f"setup.py: CMake made no {built} (the module's name is Python's EXT_SUFFIX: "
                     f"was it built for {sys.executable}?)")
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built, target)


def entry_points():
    """The pytest plugin, registered when installed (pytest11), if the package has it."""
    if (ROOT / "python" / "versor" / "pytest.py").is_file():
        return {"pytest11": ["versor.pytest = versor.pytest"]}
    return {}


# egg_info wants its folder to exist.
(ROOT / "build-python").mkdir(exist_ok=True)
setup(
    version=project_version(),
    entry_points=entry_points(),
    ext_modules=[Extension("versor._versor", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own folders beside CMake's, not in build/, where a CMake build of
    # versor keeps lib/versor/ (a wheel built from build/lib would take its plugin).
    options={"build": {"build_base": str(ROOT / "build-python" / "setuptools")},
             "egg_info": {"egg_base": str(ROOT / "build-python")}},
)
