from os import PathLike
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

Frames = Union[None, int, str, Iterable[int]]

class SceneError(ValueError):
    file: str
    line: int
    column: int
    path: str
    message: str
    error_count: int

class SystemFailure(RuntimeError): ...

class Samples:
    @property
    def frames(self) -> npt.NDArray[np.int64]: ...
    @property
    def times(self) -> npt.NDArray[np.float64]: ...
    @property
    def quaternions(self) -> npt.NDArray[np.float64]: ...
    @property
    def world(self) -> npt.NDArray[np.float64]: ...
    @property
    def objects(self) -> list[str]: ...

class Scene:
    @property
    def file(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def frame_count(self) -> int: ...
    @property
    def fps(self) -> float: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def samples(self) -> int: ...
    @property
    def objects(self) -> list[str]: ...
    @staticmethod
    def build(
        objects: Sequence[Mapping[str, Any]],
        *,
        output: Optional[Mapping[str, Any]] = None,
        camera: Optional[Mapping[str, Any]] = None,
        lights: Optional[Sequence[Mapping[str, Any]]] = None,
        check: Optional[Mapping[str, Any]] = None,
        name: str = "scene",
        base_directory: Union[str, PathLike[str]] = ".",
        allow_read: Sequence[Union[str, PathLike[str]]] = ...,
    ) -> Scene: ...
    def sample(self, frames: Frames = None) -> Samples: ...
    def render(self, frame: int, backend: Optional[str] = None) -> npt.NDArray[np.uint8]: ...
    def render_sequence(
        self,
        directory: Union[str, PathLike[str]],
        frames: Frames = None,
        pattern: str = "frame_####.png",
        jobs: int = 1,
        png_compression: int = 5,
        backend: Optional[str] = None,
        clean: bool = False,
    ) -> list[str]: ...

def load_scene(
    path: Union[str, PathLike[str]],
    allow_read: Sequence[Union[str, PathLike[str]]] = ...,
    animation: Optional[str] = None,
    camera: Optional[str] = None,
    fps: Optional[float] = None,
) -> Scene: ...

Path = Union[str, PathLike[str]]

class FrameResult:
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

class SceneResult:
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
    def status(self) -> str: ...
    def failures(self) -> List[FrameResult]: ...
    def describe(self) -> str: ...

class CheckResult:
    status: int
    scenes: List[SceneResult]
    report: Optional[str]
    summary: Optional[str]
    @property
    def passed(self) -> bool: ...
    @property
    def frames(self) -> int: ...
    @property
    def failing(self) -> int: ...
    def describe(self) -> str: ...

def check(
    scenes: Union[Path, Scene, Iterable[Union[Path, Scene]]],
    *,
    golden: Optional[Path] = None,
    golden_root: Optional[Path] = None,
    report: Optional[Path] = None,
    summary: Optional[Path] = None,
    update: Optional[str] = None,
    frames: Optional[str] = None,
    tolerances: Optional[Mapping[str, float]] = None,
    max_ignored: Optional[float] = None,
    allow_obsolete: bool = False,
    policy: Optional[Path] = None,
    pattern: str = "frame_####.png",
    jobs: Optional[int] = None,
    backend: Optional[str] = None,
    allow_read: Iterable[Path] = (),
    animation: Optional[str] = None,
    camera: Optional[str] = None,
    fps: Optional[float] = None,
    report_images: str = "failed",
) -> CheckResult: ...

def write_report(directory: Path, results: Iterable[CheckResult], summary: Optional[Path] = None) -> None: ...
