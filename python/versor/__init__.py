"""versor from Python: load a rotation-animation scene, sample it into numpy arrays, render its frames.

    import versor
    scene = versor.load_scene("scenes/demo.toml")
    s = scene.sample()              # s.times (N,), s.quaternions (N, objects, 4) wxyz, s.world (N, objects, 4, 4)
    pixels = scene.render(0)        # (height, width, 4) uint8
    scene.render_sequence("out/demo")
    built = versor.Scene.build([{"name": "a", "mesh": "cube", "keys": {"times": t, "wxyz": q}}])
    result = versor.check("scenes/demo.toml", golden_root="tests/golden")   # as `versor check`

The numbers and files are those of `versor sample`, `versor render` and `versor check`
(docs/python.md). The pytest plugin is versor.pytest (`-p versor.pytest`).
"""
from ._versor import (
    SceneError,
    SystemFailure,
    Samples,
    Scene,
    load_scene,
    __version__,
)
from .checking import CheckResult, FrameResult, SceneResult, check, write_report

__all__ = ["SceneError", "SystemFailure", "Samples", "Scene", "load_scene", "check", "write_report", "CheckResult",
           "SceneResult", "FrameResult", "__version__"]

# help() and repr() name the package, where the classes are used from.
for _type in (Samples, Scene):
    _type.__module__ = __name__
del _type
