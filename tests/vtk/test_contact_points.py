#!/usr/bin/env python3
"""The contact_points observer, read back the way ParaView reads it (VTK's XML reader when the
vtk module is installed, else the XML itself): a beam pressed by 2F onto a crossing fixed beam
(the scene of tests/hertz_coulomb/crossed_beams_scene_test.cpp) has one contact point per
step (from the initial equilibrium at t = 0 on), on the lower beam's axis at the crossing, with normal +z, normal force -2F t e_z on the
lower beam, no friction, and the Hertz gap -(2F t / k)^(2/3), k = 4/3 E* sqrt(r); and its
summary.json shows no friction evaluation and no sheet-sheet search (mu_s = 0, pairs without
sheet-sheet)."""
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

SCENE = """
bodies:
  - name: lower
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[-0.5, 0, 0], [0.5, 0, 0]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: all}
  - name: upper
    element: reissner_beam
    mesh: {generator: explicit, nodes: [[0, -0.5, 0.09999], [0, 0.5, 0.09999]], cells: [[0, 1]]}
    material: {E: 1.0e8, nu: 0.3}
    section: {r: 0.05}
    boundary:
      - {all: true, fix: [ux, uy, rx, ry, rz]}
    loads:
      - {all: true, force: [0, 0, -2.0], scale: {type: linear, slope: 1}}
interactions:
  - {type: hertz_coulomb, material: {E: [1.0e7], nu: [0.3]}, pairs: [filament-filament]}
integrator: {type: static, method: load, steps: 5, tolerance: 1e-12}
observers:
  - {type: contact_points, format: %s}
  - {type: summary}
"""

F, r, E, nu = 2.0, 0.05, 1.0e7, 0.3
k = 4.0 / 3.0 * E / (2 * (1 - nu * nu)) * math.sqrt(r)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def arrays_from_xml(path):
    piece = ET.parse(path).getroot().find("UnstructuredGrid/Piece")
    n = int(piece.get("NumberOfPoints"))
    out = {}
    for a in piece.find("PointData").findall("DataArray"):
        vals = [float(v) for v in a.text.split()]
        out[a.get("Name")] = [vals[i * len(vals) // max(n, 1):(i + 1) * len(vals) // max(n, 1)] for i in range(n)]
    pts = [float(v) for v in piece.find("Points/DataArray").text.split()]
    out["points"] = [pts[3 * i:3 * i + 3] for i in range(n)]
    return n, out


def arrays_from_vtk(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    n = grid.GetNumberOfPoints()
    out = {"points": vtk_to_numpy(grid.GetPoints().GetData()).reshape(n, 3).tolist() if n else []}
    pd = grid.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        a = vtk_to_numpy(pd.GetArray(i))
        out[pd.GetArrayName(i)] = a.reshape(n, -1).tolist()
    check(grid.GetNumberOfCells() == n, f"{path}: one vertex cell per point")
    return n, out


def main():
    tendril = sys.argv[1]
    try:
        import vtk  # noqa: F401
        readers = [arrays_from_xml, arrays_from_vtk]
    except ImportError:
        readers = [arrays_from_xml]
    for fmt in ("ascii", "binary"):
        with tempfile.TemporaryDirectory() as d:
            scene = os.path.join(d, "crossed.yaml")
            with open(scene, "w") as f:
                f.write(SCENE % fmt)
            subprocess.run([tendril, "run", scene, "--out", os.path.join(d, "out")], check=True, capture_output=True)
            # mu_s = 0 and no sheet-sheet pairs listed: no friction code ran, no sheet-sheet search.
            import json
            summary = json.load(open(os.path.join(d, "out", "summary.json")))
            q = summary["model"]["interactions"][0]["quantities"]
            check(q["friction_evaluations"] == 0 and q["searches_sheet_sheet"] == 0 and q["searches_filament_sheet"] == 0,
                  f"{fmt}: summary quantities {q}")
            check(q["searches_filament_filament"] >= 6 and summary["refused_steps"] == 0, f"{fmt}: summary {summary}")
            folder = os.path.join(d, "out", "vtk")
            series = ET.parse(os.path.join(folder, "contacts.pvd")).getroot().findall("Collection/DataSet")
            steps = [int(ds.get("file")[len("contacts_"):-4]) for ds in series]
            check(steps == list(range(len(series))) and len(series) >= 6, f"{fmt}: steps {steps} in the .pvd")
            check(float(series[-1].get("timestep")) == 1.0, f"{fmt}: the series ends at t = 1")
            check(not [f for f in os.listdir(folder) if ".tmp." in f], f"{fmt}: no temporary files left")
            for ds in series:
                t = float(ds.get("timestep"))
                path = os.path.join(folder, ds.get("file"))
                for read in readers if fmt == "ascii" else readers[1:]:  # base64 needs VTK's reader
                    n, a = read(path)
                    check(n == 1, f"{path}: one contact, got {n}")
                    if n != 1:
                        continue
                    load = 2 * F * t
                    delta = (load / k) ** (2.0 / 3.0)
                    near = lambda x, y, tol: abs(x - y) <= tol
                    check(all(near(x, y, 1e-9) for x, y in zip(a["points"][0], [0, 0, 0])), f"{path}: point {a['points'][0]}")
                    check(all(near(x, y, 1e-9) for x, y in zip(a["normal"][0], [0, 0, 1])), f"{path}: normal {a['normal'][0]}")
                    fn = a["normal_force"][0]
                    check(near(fn[2], -load, 1e-6 * load + 1e-8) and near(fn[0], 0, 1e-9) and near(fn[1], 0, 1e-9),
                          f"{path}: normal force {fn}, expected [0, 0, {-load}]")
                    check(all(v == 0 for v in a["tangential_force"][0]), f"{path}: no friction")
                    check(near(a["gap"][0][0], -delta, 1e-6 * delta + 1e-9), f"{path}: gap {a['gap'][0][0]} vs {-delta}")
                    check(a["slip"][0][0] == 0 and a["pair_kind"][0][0] == 0, f"{path}: stick, filament-filament")
                    check(sorted([a["body_a"][0][0], a["body_b"][0][0]]) == [0, 1], f"{path}: bodies 0 and 1")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
