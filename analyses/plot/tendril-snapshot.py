#!/usr/bin/python3
"""tendril-snapshot --out PNG [--tube-radius R] VTU...: a picture of one saved shape with VTK.

Lines (filaments) are drawn as tubes of radius R (default: 1/200 of the scene's size),
triangles (sheets) translucent, seen from an oblique direction, on a white background.
Renders off screen; Debian 12's VTK (python3-vtk9, built for X11 OpenGL) needs an X server
for that, so `tendril plot` runs this under xvfb-run when there is no display.
Prints "snapshot: VTK <width>x<height>" on success. Exit status: 0 done, 2 bad input, 1 failure.
"""
import argparse
import os
import sys

import vtk  # python3-vtk9

FILAMENT_COLOURS = [(0.85, 0.33, 0.10), (0.47, 0.67, 0.19), (0.49, 0.18, 0.56), (0.93, 0.69, 0.13)]
SHEET_COLOUR = (0.0, 0.45, 0.74)


def read_vtu(path):
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def cells_of_type(grid, cell_type):
    """The cells of one VTK type as polydata (lines for VTK_LINE, triangles for VTK_TRIANGLE)."""
    ids = vtk.vtkIdList()
    for c in range(grid.GetNumberOfCells()):
        if grid.GetCellType(c) == cell_type:
            ids.InsertNextId(c)
    if ids.GetNumberOfIds() == 0:
        return None
    extract = vtk.vtkExtractCells()
    extract.SetInputData(grid)
    extract.SetCellList(ids)
    surface = vtk.vtkGeometryFilter()
    surface.SetInputConnection(extract.GetOutputPort())
    surface.Update()
    return surface.GetOutput()


def tube_actor(lines, radius, colour):
    # Joined polylines give smooth tubes instead of one capped cylinder per element.
    strip = vtk.vtkStripper()
    strip.SetInputData(lines)
    tube = vtk.vtkTubeFilter()
    tube.SetInputConnection(strip.GetOutputPort())
    tube.SetRadius(radius)
    tube.SetNumberOfSides(16)
    tube.CappingOn()
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(tube.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*colour)
    actor.GetProperty().SetSpecular(0.3)
    return actor


def sheet_actor(triangles):
    normals = vtk.vtkPolyDataNormals()
    normals.SetInputData(triangles)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(*SHEET_COLOUR)
    actor.GetProperty().SetOpacity(0.25)
    return actor


def main(argv):
    ap = argparse.ArgumentParser(prog="tendril-snapshot", description=__doc__.split("\n")[0])
    ap.add_argument("vtu", nargs="+", help="VTU files of one instant (one per body)")
    ap.add_argument("--out", required=True, help="PNG to write")
    ap.add_argument("--tube-radius", type=float, help="filament radius in the picture")
    ap.add_argument("--size", default="900x900", help="picture size WIDTHxHEIGHT")
    args = ap.parse_args(argv)
    try:
        width, height = (int(v) for v in args.size.split("x"))
    except ValueError:
        print("tendril-snapshot: --size: expected WIDTHxHEIGHT, got " + args.size, file=sys.stderr)
        return 2
    grids = []
    for path in args.vtu:
        if not os.path.isfile(path):
            print("tendril-snapshot: " + path + ": not found", file=sys.stderr)
            return 2
        grids.append(read_vtu(path))
    bounds = [float("inf"), -float("inf")] * 3
    for g in grids:
        b = g.GetBounds()
        for k in range(3):
            bounds[2 * k] = min(bounds[2 * k], b[2 * k])
            bounds[2 * k + 1] = max(bounds[2 * k + 1], b[2 * k + 1])
    size = max(bounds[2 * k + 1] - bounds[2 * k] for k in range(3))
    if not size > 0:
        print("tendril-snapshot: the shapes have no extent", file=sys.stderr)
        return 1
    radius = args.tube_radius if args.tube_radius and args.tube_radius > 0 else size / 200

    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    drawn = 0
    for i, g in enumerate(grids):
        lines = cells_of_type(g, vtk.VTK_LINE)
        if lines is not None:
            renderer.AddActor(tube_actor(lines, radius, FILAMENT_COLOURS[i % len(FILAMENT_COLOURS)]))
            drawn += 1
        triangles = cells_of_type(g, vtk.VTK_TRIANGLE)
        if triangles is not None:
            renderer.AddActor(sheet_actor(triangles))
            drawn += 1
    if drawn == 0:
        print("tendril-snapshot: no lines or triangles to draw", file=sys.stderr)
        return 1
    # Translucent sheets drawn correctly regardless of the order of their triangles.
    renderer.SetUseDepthPeeling(1)
    renderer.SetMaximumNumberOfPeels(8)
    camera = renderer.GetActiveCamera()
    camera.SetFocalPoint(*[(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)])
    camera.SetPosition(*[(bounds[2 * k] + bounds[2 * k + 1]) / 2 + d * size for k, d in enumerate((1.6, -1.2, 1.1))])
    camera.SetViewUp(0, 0, 1)
    renderer.ResetCamera()

    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetAlphaBitPlanes(1)
    window.SetMultiSamples(0)
    window.AddRenderer(renderer)
    window.SetSize(width, height)
    window.Render()
    image = vtk.vtkWindowToImageFilter()
    image.SetInput(window)
    image.Update()
    tmp = args.out + ".tmp.%d.png" % os.getpid()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(tmp)
    writer.SetInputConnection(image.GetOutputPort())
    writer.Write()
    if not os.path.isfile(tmp) or os.path.getsize(tmp) == 0:
        print("tendril-snapshot: VTK wrote no image", file=sys.stderr)
        return 1
    os.replace(tmp, args.out)
    print("snapshot: VTK %dx%d" % (width, height))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
