"""versor's pytest plugin: golden-image checks of rotation renders as pytest tests.

    def test_spin(versor_check):
        versor_check("scenes/spin.toml")        # compares with <versor_golden_root>/spin/

Registered by the `pytest11` entry point `versor.pytest` when versor is installed (named as the
module, so that `-p versor.pytest` beside an installed versor loads it once); from a build tree,
`pytest -p versor.pytest` (with PYTHONPATH=<build>/python). Configured in pytest.ini,
pyproject.toml ([tool.pytest.ini_options]), tox.ini or setup.cfg:

    versor_golden_root = tests/golden           # relative to the rootdir (the ini file's folder)
    versor_backend = osmesa                     # auto, egl, egl-device, osmesa
    versor_fail = 0.02                          # tolerances over each scene's [check]:
    versor_fail_percent = 0.1                   #   versor_fail, versor_fail_percent,
                                                #   versor_hard_fail, versor_mean_fail
    versor_max_ignored = 0.5

Options: --versor-update missing|changed|all writes goldens as `versor check --update` does (the
test then passes); --versor-report DIR writes one report (index.html, junit.xml) for every scene the
run checked, at the end of the run. A failing check fails its test with the scene, each failing
frame and its figures, as `versor check` prints them.
"""
import os
import pathlib
import shutil

import pytest

import versor

_TOLERANCES = ("fail", "fail_percent", "hard_fail", "mean_fail")
_RESULTS = pytest.StashKey()


def pytest_addoption(parser):
    group = parser.getgroup("versor", "golden-image checks of versor scenes")
    group.addoption("--versor-update", choices=("missing", "changed", "all"), default=None,
                    help="write goldens: missing (new ones only), changed (failing ones), all (every checked frame, "
                         "and remove obsolete goldens); the checks then pass")
    group.addoption("--versor-report", metavar="DIR", default=None,
                    help="write one HTML report and one JUnit XML of every scene the run checks into DIR")
    group.addoption("--versor-golden-root", metavar="ROOT", default=None,
                    help="the folder of golden folders (ROOT/<scene name>/), instead of versor_golden_root")
    parser.addini("versor_golden_root", "the folder of golden folders, ROOT/<scene name>/, relative to the rootdir",
                  default="tests/golden")
    parser.addini("versor_backend", "the GL backend: auto, egl, egl-device or osmesa (default: $VERSOR_BACKEND, else auto)",
                  default="")
    for name in _TOLERANCES:
        parser.addini("versor_" + name, "the tolerance %s over each scene's [check] (`versor check --%s`)"
                      % (name, name.replace("_", "-")), default="")
    parser.addini("versor_max_ignored", "the largest share of a frame's pixels a scene may leave out", default="")
    parser.addini("versor_allow_read", "folders the scenes may read files from besides their own (one a line)",
                  type="linelist", default=[])


def _number(config, name):
    text = config.getini(name)
    if text in ("", None):
        return None
    try:
        return float(text)
    except ValueError:
        raise pytest.UsageError("%s: expected a number, found %r" % (name, text))


def _relative_to_root(config, path):
    path = pathlib.Path(os.path.expanduser(str(path)))
    return path if path.is_absolute() else pathlib.Path(config.rootpath) / path


def pytest_configure(config):
    config.stash[_RESULTS] = []
    VersorCheck(config).settings()  # a bad setting is a usage error before any test runs
    report = config.getoption("--versor-report")
    if report and not hasattr(config, "workerinput"):
        # The report shows this run: the frames an earlier run left in the folder go, as with `versor check --report`.
        shutil.rmtree(os.path.join(report, "scenes"), ignore_errors=True)


def pytest_sessionfinish(session):
    config = session.config
    report = config.getoption("--versor-report")
    results = config.stash.get(_RESULTS, [])
    if report and results:
        versor.write_report(report, results)


def pytest_terminal_summary(terminalreporter, config):
    report = config.getoption("--versor-report")
    if report and config.stash.get(_RESULTS, []):
        terminalreporter.write_line("versor report: %s, %s" % (os.path.join(report, "index.html"), os.path.join(report, "junit.xml")))


class VersorCheck:
    """The versor_check fixture: call it with a scene (a file, relative to the rootdir, or a
    versor.Scene) to check it against its goldens. Keywords are versor.check's and override the
    configuration (tolerances={'fail': 0.02}, frames='0-9', ...). Returns the versor.CheckResult,
    after failing the test when the check did not pass."""

    def __init__(self, config):
        self._config = config

    def settings(self):
        config = self._config
        given = config.getoption("--versor-golden-root")
        root = _relative_to_root(config, given if given else config.getini("versor_golden_root"))
        tolerances = {name: value for name in _TOLERANCES if (value := _number(config, "versor_" + name)) is not None}
        settings = {"golden_root": root, "update": config.getoption("--versor-update"),
                    "allow_read": [_relative_to_root(config, p) for p in config.getini("versor_allow_read")]}
        if tolerances:
            settings["tolerances"] = tolerances
        max_ignored = _number(config, "versor_max_ignored")
        if max_ignored is not None:
            settings["max_ignored"] = max_ignored
        if config.getini("versor_backend"):
            settings["backend"] = config.getini("versor_backend")
        return settings

    def __call__(self, scene, **options):
        settings = self.settings()
        if "tolerances" in options and "tolerances" in settings:
            options["tolerances"] = dict(settings["tolerances"], **options["tolerances"])
        settings.update(options)
        if not isinstance(scene, versor.Scene):
            scene = _relative_to_root(self._config, scene)
        report = self._config.getoption("--versor-report")
        result = versor.check(scene, report=report, _whole_report=False, **settings)
        if report:
            self._config.stash[_RESULTS].append(result)
        if not result.passed:
            text = result.describe()
            if settings.get("update") is None:
                missing = any(f.status == "missing" for s in result.scenes for f in s.frames)
                text += "\nto accept the frames as drawn now: pytest --versor-update %s" % ("missing" if missing else "changed")
            pytest.fail(text, pytrace=False)
        return result


@pytest.fixture
def versor_check(request):
    """Checks a scene's frames against its golden images: versor_check("scenes/spin.toml")."""
    return VersorCheck(request.config)
