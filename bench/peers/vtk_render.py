#!/usr/bin/python3
"""Renders one of versor's benchmark workloads with VTK, as a peer to compare with.

The same work as `versor render WORKLOAD`: the mesh versor exports (`versor export`, read
back by vtkGLTFReader), the orientations versor samples at every frame (`versor sample`, so
both draw exactly the same poses), the workload's camera, lights, colour, size and sample
count, and one PNG per frame through vtkPNGWriter. VTK 9.1 in Debian 12 draws through GLX
only, so this runs under Xvfb (bench/peers/compare.py starts it with xvfb-run); Mesa's
llvmpipe rasterizes, as it does for versor.

Usage: vtk_render.py WORKLOAD.toml MESH.glb SAMPLES.jsonl OUTPUT_DIR
"""
import json
import math
import os
import sys
import tomllib

from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeometry import vtkCompositeDataGeometryFilter
from vtkmodules.vtkIOGeometry import vtkGLTFReader
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (vtkActor, vtkLight, vtkPolyDataMapper, vtkRenderer,
                                         vtkRenderWindow, vtkWindowToImageFilter)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (registers the OpenGL render window)


def orientations(samples_path):
    """The per-frame rotation (w, x, y, z) of the workload's single object."""
    frames = {}
    with open(samples_path) as samples:
        for line in samples:
            record = json.loads(line)
            frames[record["frame"]] = record["wxyz"]
    return [frames[f] for f in sorted(frames)]


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    workload_path, mesh_path, samples_path, output = sys.argv[1:]
    with open(workload_path, "rb") as f:
        workload = tomllib.load(f)
    width, height = workload["output"]["size"]
    samples = workload["output"].get("samples", 4)
    camera_spec = workload["camera"]
    color = workload["object"][0].get("color", [0.8, 0.8, 0.8])

    reader = vtkGLTFReader()
    reader.SetFileName(mesh_path)
    geometry = vtkCompositeDataGeometryFilter()
    geometry.SetInputConnection(reader.GetOutputPort())
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(geometry.GetOutputPort())
    mapper.ScalarVisibilityOff()

    actor = vtkActor()
    actor.SetMapper(mapper)
    surface = actor.GetProperty()
    surface.SetColor(*color)
    surface.SetInterpolationToPhong()
    surface.SetSpecular(0.25)
    surface.SetSpecularPower(64)

    renderer = vtkRenderer()
    renderer.AddActor(actor)
    renderer.SetBackground(0.1, 0.1, 0.12)
    renderer.RemoveAllLights()
    renderer.AutomaticLightCreationOff()
    lights = workload.get("light", [{"type": "directional", "direction": [-1, -2, -1], "intensity": 0.9},
                                    {"type": "ambient", "intensity": 0.2}])
    for spec in lights:
        if spec["type"] == "ambient":
            surface.SetAmbient(spec.get("intensity", 0.2))
            continue
        light = vtkLight()
        light.SetLightTypeToSceneLight()
        light.PositionalOff()
        dx, dy, dz = spec.get("direction", [-1, -2, -1])
        light.SetPosition(-dx, -dy, -dz)
        light.SetFocalPoint(0, 0, 0)
        light.SetIntensity(spec.get("intensity", 1.0))
        renderer.AddLight(light)

    camera = renderer.GetActiveCamera()
    camera.SetPosition(*camera_spec["position"])
    camera.SetFocalPoint(*camera_spec.get("target", [0, 0, 0]))
    camera.SetViewUp(0, 1, 0)
    camera.SetViewAngle(camera_spec.get("fov", 40))  # vertical, as versor's

    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(samples)
    window.SetSize(width, height)
    window.AddRenderer(renderer)

    capture = vtkWindowToImageFilter()
    capture.SetInput(window)
    capture.ReadFrontBufferOff()
    writer = vtkPNGWriter()
    writer.SetInputConnection(capture.GetOutputPort())

    os.makedirs(output, exist_ok=True)
    for frame, (w, x, y, z) in enumerate(orientations(samples_path)):
        pose = vtkTransform()
        angle = 2.0 * math.degrees(math.atan2(math.sqrt(x * x + y * y + z * z), w))
        if angle != 0.0:
            pose.RotateWXYZ(angle, x, y, z)
        actor.SetUserTransform(pose)
        renderer.ResetCameraClippingRange()
        window.Render()
        capture.Modified()
        writer.SetFileName(os.path.join(output, "frame_%04d.png" % frame))
        writer.Write()


if __name__ == "__main__":
    main()
