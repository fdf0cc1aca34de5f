"""examples/dask_batch.py (issue 17): on a LocalCluster of 2 worker processes over 3 generated
meshes and one broken file, the same folders and summary.csv as `ramus batch` — the same rows but
the seconds, the same U in param.ply, the same trees."""
import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from test_ramus import read_binary_ply, tube, write_obj

pytest.importorskip("distributed")

RAMUS = os.environ.get("RAMUS_BINARY", "ramus")
EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "dask_batch.py")


def summary(folder):
    with open(os.path.join(folder, "summary.csv")) as f:
        return {row["name"]: row for row in csv.DictReader(f)}


def test_dask_batch_equals_ramus_batch(tmp_path):
    inputs = tmp_path / "in"
    inputs.mkdir()
    for name, (n, m, h) in {"thin": (16, 20, 5.0), "mid": (24, 30, 6.0),
                            "long": (20, 60, 12.0)}.items():
        V, F = tube(n=n, m=m, h=h)
        write_obj(str(inputs / f"{name}.obj"), V, F)
    (inputs / "broken.ply").write_text("ply\nformat nonsense\n")
    cli, dask = tmp_path / "cli", tmp_path / "dask"
    assert subprocess.run([RAMUS, "batch", str(inputs), "--out", str(cli)]).returncode == 1
    run = subprocess.run([sys.executable, EXAMPLE, str(inputs), "--out", str(dask), "--workers",
                          "2"], capture_output=True, text=True, env=os.environ.copy())
    assert run.returncode == 1, run.stdout + run.stderr
    a, b = summary(cli), summary(dask)
    assert sorted(a) == sorted(b) == ["broken", "long", "mid", "thin"]
    for name in a:
        for column in ("status", "vertices", "triangles", "ends", "error"):
            assert a[name][column] == b[name][column], (name, column, a[name], b[name])
    assert a["broken"]["status"] == "failed" and "broken.ply" in a["broken"]["error"]
    for name in ("thin", "mid", "long"):
        u_cli = read_binary_ply(str(cli / name / "param.ply"))["u"]
        u_dask = read_binary_ply(str(dask / name / "param.ply"))["u"]
        assert np.array_equal(u_cli, u_dask), name
        with open(cli / name / "tree.json") as f:
            tree_cli = json.load(f)
        with open(dask / name / "tree.json") as f:
            tree_dask = json.load(f)
        assert len(tree_cli["branches"]) == len(tree_dask["branches"])
        for x, y in zip(tree_cli["branches"], tree_dask["branches"]):
            assert abs(x["length"] - y["length"]) < 1e-9 * max(1.0, x["length"])
        for f in ("report.json", "centerlines.vtk", "result.json"):
            assert (dask / name / f).exists(), (name, f)
