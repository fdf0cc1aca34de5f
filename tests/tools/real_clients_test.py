#!/usr/bin/env python3
"""Outputs other tools read, read by those tools (issue 14, item 5).

`ramus param` writes a generated open tube as PLY, VTK and OBJ; meshio (python3-meshio) reads the
PLY and the OBJ and VTK (python3-vtk9) the legacy-VTK polydata (meshio 5.0 reads no POLYDATA):
the same points and triangles, and the per-vertex fields (geodesic, u, feature, branch, branch_u)
equal across formats and clients; VTK reads the vessel tree's centre lines (`--centerlines`). `ramus render --dump` writes the dump; OpenCV
(python3-opencv) reads the PFMs and the PNGs: plain headers, the documented values (depth > 0
exactly on surface pixels, position NaN on the background).

Usage: real_clients_test.py RAMUS_BINARY. Exits 77 (ctest: skipped) with a message when a client
is not installed, 1 on a failed check.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

try:
    import numpy as np
    import meshio
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    import cv2
except ImportError as e:  # a client is absent: skip, saying which
    print(f"real_clients_test: skipped: {e}")
    sys.exit(77)

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print(f"FAILED: {what}")


def tube_obj(path, r=1.0, h=6.0, n=24, m=30):
    with open(path, "w") as f:
        for j in range(m + 1):
            for i in range(n):
                a = 2 * math.pi * i / n
                f.write(f"v {r * math.cos(a):.9g} {r * math.sin(a):.9g} {h * j / m:.9g}\n")
        for j in range(m):
            for i in range(n):
                a = j * n + i + 1
                b = j * n + (i + 1) % n + 1
                f.write(f"f {a} {b} {b + n}\nf {a} {b + n} {a + n}\n")


def vtk_read(path):
    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(path)
    reader.ReadAllScalarsOn()  # every SCALARS array, not only the first
    reader.ReadAllFieldsOn()
    reader.Update()
    poly = reader.GetOutput()
    points = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
    fields = {}
    pd = poly.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        fields[pd.GetArrayName(k)] = vtk_to_numpy(pd.GetArray(k)).astype(np.float64)
    return points, poly.GetNumberOfPolys(), fields


def main():
    ramus = sys.argv[1]
    with tempfile.TemporaryDirectory() as d:
        obj = os.path.join(d, "tube.obj")
        tube_obj(obj)
        outs = {ext: os.path.join(d, "p" + ext) for ext in (".ply", ".vtk", ".obj")}
        for ext, path in outs.items():
            subprocess.run([ramus, "param", obj, "--root", "0", "--out", path], check=True)

        ply = meshio.read(outs[".ply"])
        obj_meshio = meshio.read(outs[".obj"])
        points, polys, vtk_fields = vtk_read(outs[".vtk"])
        n = ply.points.shape[0]
        check(n == 24 * 31, f"PLY vertex count {n}")
        tri = ply.cells_dict.get("triangle")
        check(tri is not None and tri.shape[0] == 2 * 24 * 30, "PLY triangles")
        check(polys == 2 * 24 * 30, f"VTK triangles {polys}")
        for name, other in (("VTK/vtk", points),
                            ("OBJ/meshio", obj_meshio.points)):
            check(other.shape == ply.points.shape and
                  np.allclose(other, ply.points, atol=1e-6), f"{name} points equal the PLY's")
        for field in ("geodesic", "u", "feature", "branch", "branch_u"):
            check(field in ply.point_data, f"PLY has '{field}' (meshio)")
            check(field in vtk_fields, f"VTK has '{field}' (vtk)")
            if field in ply.point_data and field in vtk_fields:
                a = np.asarray(ply.point_data[field], dtype=np.float64).ravel()
                check(np.allclose(a, vtk_fields[field].ravel(), rtol=1e-6, atol=1e-6),
                      f"'{field}' PLY (meshio) == VTK (vtk)")
        u = np.asarray(ply.point_data.get("u", np.zeros(1))).ravel()
        check(u.min() >= 0.0 and u.max() > 5.0, f"U range {u.min()}..{u.max()}")

        # The vessel tree's centre lines (issue 16) read by VTK: one polyline along the tube's
        # axis, radius 1 (point data), branch 0 (cell data); the tree JSON says the same.
        lines = os.path.join(d, "lines.vtk")
        tree_json = os.path.join(d, "tree.json")
        subprocess.run([ramus, "param", obj, "--root", "0", "--tree", tree_json,
                        "--centerlines", lines], check=True)
        reader = vtk.vtkPolyDataReader()
        reader.SetFileName(lines)
        reader.ReadAllScalarsOn()
        reader.Update()
        poly = reader.GetOutput()
        check(poly.GetNumberOfLines() == 1, f"VTK reads {poly.GetNumberOfLines()} centre lines")
        pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(np.float64)
        radius = poly.GetPointData().GetArray("radius")
        branch = poly.GetCellData().GetArray("branch")
        check(radius is not None and branch is not None, "centre lines carry radius and branch")
        if radius is not None and branch is not None and len(pts) > 2:
            r = vtk_to_numpy(radius)
            check(np.abs(r[1:-1] - 1.0).max() < 0.05, f"centre-line radius {r.min()}..{r.max()}")
            check(int(vtk_to_numpy(branch)[0]) == 0, "centre line's branch id")
            check(np.hypot(pts[:, 0], pts[:, 1]).max() < 0.1, "centre line on the tube's axis")
        with open(tree_json) as f:
            tree = json.load(f)
        check([n["kind"] for n in tree["nodes"]] == ["root", "end"], f"tree nodes {tree['nodes']}")
        check(len(tree["branches"]) == 1 and abs(tree["branches"][0]["length"] - 6.0) < 0.3,
              f"tree branches {tree['branches']}")
        if "branch_u" in ply.point_data:
            bu = np.asarray(ply.point_data["branch_u"], dtype=np.float64).ravel()
            check(bu.min() >= 0.0 and abs(bu.max() - tree["branches"][0]["length"]) < 1e-3,
                  f"branch_u {bu.min()}..{bu.max()}")

        dump = os.path.join(d, "dump")
        png = os.path.join(d, "frame.png")
        subprocess.run([ramus, "render", outs[".ply"], "--size", "320x240", "--style",
                        "hatching,contour", "--dump", dump, "--out", png], check=True)
        image = cv2.imread(png, cv2.IMREAD_UNCHANGED)
        check(image is not None and image.shape[:2] == (240, 320), "OpenCV reads the PNG")
        mask = cv2.imread(os.path.join(dump, "mask.png"), cv2.IMREAD_UNCHANGED)
        check(mask is not None and mask.shape == (240, 320), "OpenCV reads mask.png")
        pfm = {}
        for name in ("depth", "contour_depth", "seed", "v", "u", "position"):
            img = cv2.imread(os.path.join(dump, name + ".pfm"), cv2.IMREAD_UNCHANGED)
            check(img is not None, f"OpenCV reads {name}.pfm")
            if img is not None:
                want = (240, 320, 3) if name == "position" else (240, 320)
                check(img.shape == want, f"{name}.pfm shape {img.shape}")
                pfm[name] = img
        if mask is not None and "depth" in pfm and "position" in pfm:
            surface = mask == 128
            background = mask == 0
            check(surface.sum() > 1000, f"surface pixels {surface.sum()}")
            check(bool((pfm["depth"][surface] > 0).all()), "depth > 0 on the surface")
            check(bool((pfm["depth"][background] == 0).all()), "depth 0 on the background")
            check(bool(np.isnan(pfm["position"][background]).all()), "position NaN on background")
            # OpenCV returns the three channels as B, G, R = z, y, x.
            p = pfm["position"][surface]
            radius = np.hypot(p[:, 2], p[:, 1])
            inside = (p[:, 0] > 0.2) & (p[:, 0] < 5.8)
            check(inside.sum() > 500 and np.abs(radius[inside] - 1.0).max() < 0.03,
                  "position lies on the tube (OpenCV's channel order)")
    if failures:
        print(f"real_clients_test: {len(failures)} failed check(s)")
        return 1
    print("real_clients_test: meshio, VTK and OpenCV read every output")
    return 0


if __name__ == "__main__":
    sys.exit(main())
