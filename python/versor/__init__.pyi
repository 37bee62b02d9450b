from os import PathLike
from typing import Iterable, Optional, Sequence, Union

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
