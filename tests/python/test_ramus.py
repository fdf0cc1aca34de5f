"""The Python module `ramus` (issue 17): the same results as the command line, errors as Python
exceptions with the command line's messages, reroot on the kept factorizations, the vessel tree,
headless renders, and the GIL released (two threads at once beat one after the other)."""
import math
import os
import subprocess
import tempfile
import threading
import time

import numpy as np
import pytest

import ramus

RAMUS = os.environ.get("RAMUS_BINARY", "ramus")
SHARED = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "meshes")


def tube(r=1.0, h=6.0, n=24, m=30):
    """An open tube along z: (m + 1) rings of n vertices."""
    V = [(r * math.cos(2 * math.pi * i / n), r * math.sin(2 * math.pi * i / n), h * j / m)
         for j in range(m + 1) for i in range(n)]
    F = []
    for j in range(m):
        for i in range(n):
            a, b = j * n + i, j * n + (i + 1) % n
            F += [(a, b, b + n), (a, b + n, a + n)]
    return np.array(V, dtype=np.float64), np.array(F, dtype=np.int32)


def write_obj(path, V, F):
    with open(path, "w") as f:
        for v in V:
            f.write("v %.17g %.17g %.17g\n" % tuple(v))
        for t in F:
            f.write("f %d %d %d\n" % tuple(t + 1))


def read_binary_ply(path):
    """Vertex properties of a binary little-endian PLY as written by `ramus param`."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.index(b"end_header\n") + len(b"end_header\n")
    header = data[:end].decode().splitlines()
    count, props, types = 0, [], {"float": "<f4", "uchar": "u1", "int": "<i4"}
    in_vertex = False
    for line in header:
        words = line.split()
        if words[:2] == ["element", "vertex"]:
            count, in_vertex = int(words[2]), True
        elif words[:1] == ["element"]:
            in_vertex = False
        elif words[:1] == ["property"] and in_vertex:
            props.append((words[2], types[words[1]]))
    return np.frombuffer(data, dtype=np.dtype(props), count=count, offset=end)


def test_read_mesh_gives_numpy_arrays(tmp_path):
    V, F = tube()
    path = str(tmp_path / "tube.obj")
    write_obj(path, V, F)
    V2, F2 = ramus.read_mesh(path)
    assert V2.dtype == np.float64 and V2.shape == V.shape
    assert F2.dtype == np.int32 and F2.shape == F.shape
    assert np.allclose(V2, V) and (F2 == F).all()


def test_parameterize_equals_the_command_line(tmp_path):
    V, F = tube()
    obj = str(tmp_path / "tube.obj")
    write_obj(obj, V, F)
    ply = str(tmp_path / "p.ply")
    subprocess.run([RAMUS, "param", obj, "--root", "0", "--out", ply], check=True)
    cli = read_binary_ply(ply)
    p = ramus.parameterize(V, F, root=0)
    assert p.vertices.shape == V.shape and p.faces.shape == F.shape
    # The PLY holds float32: equal to its precision.
    assert np.allclose(cli["u"], p.u, rtol=1e-6, atol=1e-6)
    assert np.allclose(cli["geodesic"], p.g, rtol=1e-6, atol=1e-6)
    assert (cli["feature"] == p.feature).all()
    assert (cli["branch"] == p.tree()["branch"]).all()
    assert p.root == 0 and p.root_source == "user"
    assert p.source["kind"] == "vertex"
    assert p.u[0] == 0.0 and p.u.min() >= 0.0
    assert p.critical["minima"] == 1
    assert p.timings["total"] > 0.0


@pytest.mark.skipif(not os.path.exists(os.path.join(SHARED, "aorta_bifurcation_closed.ply")),
                    reason="../shared/data absent")
def test_real_mesh_automatic_root_and_tree():
    V, F = ramus.read_mesh(os.path.join(SHARED, "aorta_bifurcation_closed.ply"))
    p = ramus.parameterize(V, F)
    assert p.root_source == "auto"
    tree = p.tree()
    kinds = sorted(n["kind"] for n in tree["nodes"])
    assert kinds == ["end", "end", "junction", "root"]
    assert len(tree["branches"]) == 3 and len(tree["centerlines"]) == 3
    points, radius = tree["centerlines"][0]
    assert points.shape[1] == 3 and radius.shape == (points.shape[0],)


def test_reroot_reuses_the_factorizations():
    V, F = tube()
    p = ramus.parameterize(V, F, root=0)
    q = p.reroot(400)
    assert q.u[400] == 0.0 and q.root == 400
    assert not np.allclose(q.u, p.u)
    assert p.u[0] == 0.0  # the original is unchanged


def test_one_use_gives_the_same_parameterization_and_refuses_reroot():
    V, F = tube()
    p = ramus.parameterize(V, F, root=0)
    once = ramus.parameterize(V, F, root=0, reusable=False)
    assert np.array_equal(once.u, p.u) and np.array_equal(once.g, p.g)
    assert np.array_equal(once.feature, p.feature)
    with pytest.raises(ValueError, match="reroot"):
        once.reroot(400)


def test_bad_input_raises_with_the_command_line_message(tmp_path):
    with pytest.raises(FileNotFoundError, match="no such file"):
        ramus.read_mesh(str(tmp_path / "missing.ply"))
    broken = tmp_path / "broken.ply"
    broken.write_text("ply\nformat nonsense\n")
    with pytest.raises(ValueError, match="broken.ply"):
        ramus.read_mesh(str(broken))
    V, F = tube()
    with pytest.raises(ValueError, match="out of range"):
        ramus.parameterize(V, F, root=len(V))
    with pytest.raises(ValueError):
        ramus.parameterize(V[:, :2], F)
    with pytest.raises(ValueError):
        ramus.parameterize(V, F, components="some")
    bad = V.copy()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError):
        ramus.parameterize(bad, F)


def test_render_gives_an_rgba_image():
    V, F = tube()
    p = ramus.parameterize(V, F, root=0)
    try:
        img = ramus.render(p.vertices, p.faces, p.u, style="hatching,contour", size=(160, 120))
    except RuntimeError as e:
        if "no Vulkan device" in str(e):
            pytest.skip(str(e))
        raise
    assert img.shape == (120, 160, 4) and img.dtype == np.uint8
    background = img[0, 0]
    drawn = (np.abs(img.astype(int) - background.astype(int)).sum(axis=2) > 30).mean()
    assert 0.05 < drawn < 0.9
    branches = ramus.render(p.vertices, p.faces, p.u, style="branches", size=(160, 120),
                            branch=p.tree()["branch"])
    assert branches.shape == (120, 160, 4)
    with pytest.raises(ValueError, match="sparkles"):
        ramus.render(p.vertices, p.faces, p.u, style="sparkles", size=(16, 16))


def test_two_threads_at_once_beat_one_after_the_other():
    # A long, thin tube (64k triangles), shaped like a vessel: each call takes long enough to time,
    # and its factorizations stay simplicial (on a fill-heavy grid CHOLMOD's supernodal backend
    # calls OpenBLAS, which serializes its buffers across threads: measured 1.1x instead of 1.8x).
    # threads=1: each call on its own thread only (left to its defaults, one call already keeps
    # ~1.5 of this machine's 2 cores busy, and two at once could not show the GIL released).
    V, F = tube(n=16, m=2000, h=400.0)

    def one():
        return ramus.parameterize(V, F, root=0, threads=1)

    # Warm up both ways: the process keeps its heap (parameterize tunes malloc), and two calls at
    # once need twice one call's memory, which a first concurrent round would fault in.
    warm = [threading.Thread(target=one) for _ in range(2)]
    for t in warm:
        t.start()
    for t in warm:
        t.join()
    assert np.array_equal(one().u, ramus.parameterize(V, F, root=0).u)  # threads change nothing

    # Best of three rounds each way: one thread's malloc arena is shared (parameterize tunes it
    # as the command line does), and when both calls hit their allocation-heavy stages at once a
    # round takes ~1.5x longer (measured: bimodal, 0.18 or 0.29 s against 0.28 s one after the
    # other); the best round shows what the released GIL allows.
    sequential, concurrent = float("inf"), float("inf")
    for _ in range(3):
        t0 = time.perf_counter()
        a = one()
        b = one()
        sequential = min(sequential, time.perf_counter() - t0)
        results = [None, None]

        def run(i):
            results[i] = one()

        threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
        t0 = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        concurrent = min(concurrent, time.perf_counter() - t0)
        assert np.array_equal(results[0].u, a.u) and np.array_equal(results[1].u, b.u)
    print(f"two parameterize calls: {sequential:.3f} s one after the other, "
          f"{concurrent:.3f} s on two threads (best of three)")
    assert concurrent < sequential
    # The GIL is free during the call: a Python thread counts on meanwhile.
    counter = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1

    counting = threading.Thread(target=count)
    counting.start()
    time.sleep(0.01)
    before = counter[0]
    one()
    during = counter[0] - before
    stop.set()
    counting.join()
    assert during > 1000, during
