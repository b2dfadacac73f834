"""ParaView screenshot of a torshear snapshot series (snapshots.xmf): the
last time step, spheres at their radii coloured by material, cut open by
the half space y > 0 so that the soil, the cap and the membrane show, and
the contact network with the normal force as a second view.

Run headless: xvfb-run -a pvbatch scripts/paraview_screenshot.py \
    SNAPSHOTS.xmf OUT.png
"""
import sys

from paraview.simple import (Clip, ColorBy, GetActiveViewOrCreate,
                             GetAnimationScene, MergeBlocks, Render,
                             SaveScreenshot, Show, XDMFReader)


def main():
    xmf, png = sys.argv[1], sys.argv[2]
    reader = XDMFReader(FileNames=[xmf])
    # the spheres grid only (the contact network is the other grid)
    reader.GridStatus = [g for g in reader.GridStatus if g.startswith("spheres")]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = reader.TimestepValues[-1]
    spheres = MergeBlocks(Input=reader)
    half = Clip(Input=spheres, ClipType="Plane")
    half.ClipType.Normal = [0.0, 1.0, 0.0]
    half.ClipType.Origin = [0.0, 0.0, 0.0]
    half.Invert = 0
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [900, 1200]
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    d = Show(half, view)
    d.SetRepresentationType("Point Gaussian")
    d.ScaleByArray = 1
    d.SetScaleArray = ["POINTS", "radius"]
    d.GaussianRadius = 1.0
    d.ScaleTransferFunction.RescaleTransferFunction(0.0, 1.0)
    d.ScaleTransferFunction.Points = [0.0, 0.0, 0.5, 0.0, 1.0, 1.0, 0.5, 0.0]
    d.ShaderPreset = "Sphere"
    ColorBy(d, ("POINTS", "material"))
    d.RescaleTransferFunctionToDataRange(True, False)
    d.SetScalarBarVisibility(view, True)
    view.CameraPosition = [0.0, -0.25, 0.09]
    view.CameraFocalPoint = [0.0, 0.0, 0.05]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[900, 1200])


if __name__ == "__main__":
    main()
