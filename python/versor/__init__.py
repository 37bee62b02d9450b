"""versor from Python: load a rotation-animation scene, sample it into numpy arrays, render its frames.

    import versor
    scene = versor.load_scene("scenes/demo.toml")
    s = scene.sample()              # s.times (N,), s.quaternions (N, objects, 4) wxyz, s.world (N, objects, 4, 4)
    pixels = scene.render(0)        # (height, width, 4) uint8
    scene.render_sequence("out/demo")

The numbers and files are those of `versor sample` and `versor render` (docs/python.md).
"""
from ._versor import (
    SceneError,
    SystemFailure,
    Samples,
    Scene,
    load_scene,
    __version__,
)

__all__ = ["SceneError", "SystemFailure", "Samples", "Scene", "load_scene", "__version__"]

# help() and repr() name the package, where the classes are used from.
for _type in (Samples, Scene):
    _type.__module__ = __name__
del _type
