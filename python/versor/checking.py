"""versor.check: render scenes and compare their frames with golden images, as `versor check` does.

The goldens read and written, the report (index.html, junit.xml) and the Markdown summary are the
command's for the same options; the result is returned instead of printed."""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Optional, Tuple

from . import _versor

# The exit statuses `versor check` ends with, by name.
STATUS_NAMES = {0: "passed", 1: "failed", 2: "bad input", 3: "system failure"}


@dataclass(frozen=True)
class FrameResult:
    """One frame's comparison, with the figures of the command's line for it.

    status: 'exact' (the same pixels), 'pass' (within the tolerances), 'fail', 'mismatch'
    (another size), 'unreadable' (a golden that is no image), 'missing' (no golden),
    'unrecorded' (the golden disagrees with its folder's manifest) or 'updated' (the golden
    was written by this run). message is the command's text for the frame."""

    frame: int
    status: str
    passed: bool
    message: str
    golden: str
    actual: str
    diff: str
    max_error: float
    mean_error: float
    max_at: Tuple[int, int, int]
    differing: int
    differing_percent: float
    compared: int
    ignored: int
    width: int
    height: int

    def __str__(self) -> str:
        return "frame %d: %s" % (self.frame, self.message)


@dataclass(frozen=True)
class SceneResult:
    """One scene of the check: each frame's result, or why it was not checked (problem)."""

    name: str
    file: str
    problem: str
    line: int
    passed: bool
    orphan_folder: bool
    accept_command: str
    sheet: str
    failure_summary: str
    frames: List[FrameResult]
    failing: int
    written: List[str]
    removed: List[str]
    obsolete: List[str]
    obsolete_failing: List[str]
    record_problems: List[str]
    manifest_written: bool
    environment_note: str
    tolerances: Dict[str, float]

    @property
    def status(self) -> str:
        """'passed', 'failed', or 'not checked' (the scene did not load, its goldens are not a folder, ...)."""
        return "not checked" if self.problem else "passed" if self.passed else "failed"

    def failures(self) -> List[FrameResult]:
        return [f for f in self.frames if not f.passed]

    def describe(self) -> str:
        """What failed, one line each, as `versor check` prints it: the scene, each failing frame with
        its figures, the golden folder's problems, and the command that accepts the frames."""
        if self.passed:
            return "scene %s: passed (%d frames)" % (self.name, len(self.frames))
        if self.problem:
            return "scene %s: NOT CHECKED: %s" % (self.name, self.problem)
        lines = ["%s frame %d: %s" % (self.name, f.frame, f.message) for f in self.failures()]
        lines += ["%s FAIL: %s" % (self.name, p) for p in self.record_problems]
        lines += ["%s FAIL: obsolete golden: %s" % (self.name, g) for g in self.obsolete_failing]
        if self.orphan_folder:
            lines.append("FAIL: golden folder with no scene in the suite: %s" % self.file)
        if self.environment_note:
            lines.append("%s note: %s" % (self.name, self.environment_note))
        if self.accept_command:
            lines.append("to accept this scene's frames as they are now: %s" % self.accept_command)
        return "\n".join(lines)


@dataclass(frozen=True)
class CheckResult:
    """The whole check: status is `versor check`'s exit status (0 passed, 1 frames differ, 2 bad
    input, 3 a failure of the system); scenes in the order checked, then golden folders whose
    scene is gone (when a folder or glob named the suite)."""

    status: int
    scenes: List[SceneResult]
    report: Optional[str] = None
    summary: Optional[str] = None
    _checks: Any = field(default=None, repr=False, compare=False)

    @property
    def passed(self) -> bool:
        return self.status == 0

    def __bool__(self) -> bool:
        return self.passed

    @property
    def frames(self) -> int:
        return sum(len(s.frames) for s in self.scenes)

    @property
    def failing(self) -> int:
        return sum(s.failing for s in self.scenes)

    def describe(self) -> str:
        """Every scene that did not pass (as SceneResult.describe), then the command's last line."""
        lines = [s.describe() for s in self.scenes if not s.passed]
        passing = sum(1 for s in self.scenes if s.passed)
        lines.append("versor check: %d of %d frames pass, %d of %d scenes pass"
                     % (self.frames - self.failing, self.frames, passing, len(self.scenes)))
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.describe()


def _path(value) -> Optional[str]:
    return None if value is None else os.fspath(value)


def check(scenes, *, golden=None, golden_root=None, report=None, summary=None, update: Optional[str] = None,
          frames: Optional[str] = None, tolerances: Optional[Dict[str, float]] = None, max_ignored: Optional[float] = None,
          allow_obsolete: bool = False, policy=None, pattern: str = "frame_####.png", jobs: Optional[int] = None,
          backend: Optional[str] = None, allow_read: Iterable = (), animation: Optional[str] = None,
          camera: Optional[str] = None, fps: Optional[float] = None, report_images: str = "failed",
          _whole_report: bool = True) -> CheckResult:
    """Renders each scene's frames that have goldens and compares them, as `versor check` does.

    scenes: a scene file, a folder of them or a glob (as the command takes them), a versor.Scene
    (loaded or built), or a list of any of these. golden: the golden folder of one scene
    (--golden); golden_root: ROOT, whose ROOT/<scene name>/ holds each scene's (--golden-root;
    {backend}, {renderer} and {mesa} in it name the GL that draws).
    report: a folder for one HTML report, JUnit XML and report.json of every scene (--report;
    `versor accept REPORT` takes its frames); report_images: 'failed' (passing frames as
    thumbnails) or 'all', the frames the report embeds at full size (--report-images); summary: a
    Markdown file (--summary). update: 'missing', 'changed', 'all' or 'obsolete', two joined by a
    comma (--update). frames: narrows the frames checked ('0-9:3'; --frames). tolerances: a dict of
    fail, fail_percent, hard_fail and mean_fail over each scene's [check] (--fail, ...);
    max_ignored, allow_obsolete, policy, pattern, jobs, backend, allow_read, animation, camera and
    fps: as the command's options of those names.

    Returns a CheckResult; raises ValueError for arguments the command would refuse, SceneError for
    a policy file with errors, SystemFailure when the report cannot be written. A scene that does
    not load is not raised: its SceneResult says why (status 'not checked')."""
    status, found, checks = _versor._check(
        scenes, _path(golden), _path(golden_root), _path(report), _path(summary), update, frames, bool(allow_obsolete),
        max_ignored, tolerances, _path(policy), pattern, jobs, backend, [os.fspath(p) for p in allow_read], animation,
        camera, fps, report_images, _whole_report)
    results = []
    for s in found:
        s = dict(s)
        s["frames"] = [FrameResult(**f) for f in s["frames"]]
        results.append(SceneResult(**s))
    return CheckResult(status, results, _path(report), _path(summary), checks)


def write_report(directory, results: Iterable[CheckResult], summary=None) -> None:
    """Writes one report (DIRECTORY/index.html, DIRECTORY/junit.xml) of the scenes of several checks,
    and a Markdown summary when `summary` names a file: the pytest plugin's one report for a run.
    Each check's frames must be in DIRECTORY/scenes/ already (check(report=DIRECTORY) puts them there)."""
    _versor._write_report(os.fspath(directory), [r._checks for r in results], _path(summary))
