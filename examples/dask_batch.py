#!/usr/bin/env python3
"""A dataset through Ramus on Dask distributed, beyond one machine.

    python3 examples/dask_batch.py INPUTS... --out DIR [--scheduler ADDRESS] [--workers N]
                                   [--threads T]

The same per-mesh job as `ramus batch` (../shared/DESIGN.md), through the Python module on a
`distributed` cluster: the scheduler given (workers started elsewhere with `dask-worker ADDRESS`,
each able to `import ramus`), or a LocalCluster of N single-threaded worker processes. Writes the
same layout as `ramus batch`: DIR/<name>/param.ply, report.json, tree.json, centerlines.vtk and,
last, result.json; DIR/summary.csv (name, status, vertices, triangles, ends, seconds, error),
rewritten as meshes finish. Each mesh runs on T threads (`ramus.parameterize(threads=T)`; by
default 1 when the LocalCluster's workers fill the cores, as `ramus batch` does, else the
module's defaults). Resumable (meshes whose result.json says ok are skipped); a failing
mesh — an error, or a worker it kills — is recorded and the rest go on; exit 1 when any failed.
"""
import argparse
import csv
import json
import os
import sys
import time

MESH_EXTENSIONS = {".ply", ".obj", ".stl", ".off", ".gltf", ".glb", ".vtk"}
COLUMNS = ["name", "status", "vertices", "triangles", "ends", "seconds", "error"]


def expand_inputs(inputs):
    """Files as given; a folder gives its mesh files, sorted (as `ramus batch`)."""
    out = []
    for path in inputs:
        if os.path.isdir(path):
            out += sorted(os.path.join(path, f) for f in os.listdir(path)
                          if os.path.isfile(os.path.join(path, f)) and
                          os.path.splitext(f)[1].lower() in MESH_EXTENSIONS)
        else:
            out.append(path)
    return out


def folder_names(paths):
    """The file's stem, then "_2", "_3" ... for repeats (as `ramus batch`)."""
    seen, names = {}, []
    for path in paths:
        stem = os.path.splitext(os.path.basename(path))[0] or "mesh"
        seen[stem] = seen.get(stem, 0) + 1
        names.append(stem if seen[stem] == 1 else f"{stem}_{seen[stem]}")
    return names


def process_mesh(path, folder, name, threads=0):
    """One mesh, on a worker: the files of `ramus param --out --report --tree --centerlines`."""
    import ramus

    start = time.perf_counter()
    row = {"name": name, "status": "failed", "vertices": 0, "triangles": 0, "ends": 0,
           "seconds": 0.0, "error": ""}
    os.makedirs(folder, exist_ok=True)
    try:
        V, F = ramus.read_mesh(path)
        # One use, as `ramus batch`'s children: no reroot, so the heat factorization goes early.
        p = ramus.parameterize(V, F, threads=threads, reusable=False)
        tree = p.tree()
        ramus.write_param(os.path.join(folder, "param.ply"), p)
        ramus.write_centerlines(os.path.join(folder, "centerlines.vtk"), p)
        with open(os.path.join(folder, "tree.json"), "w") as f:
            json.dump({"nodes": tree["nodes"], "branches": tree["branches"]}, f, indent=2)
        ends = sum(1 for n in tree["nodes"] if n["kind"] == "end")
        report = {
            "mesh": {"vertices": len(p.vertices), "triangles": len(p.faces)},
            "root": {"vertex": p.root, "position": list(map(float, p.vertices[p.root])),
                     "source": p.root_source},
            "source": {"kind": p.source["kind"], "vertices": len(p.source["vertices"])},
            "u_critical": p.critical,
            "endpoints": [{"vertex": int(v), "position": list(map(float, p.vertices[v]))}
                          for v in p.endpoints],
            "features": {"endpoints": [int(v) for v in p.feature_endpoints],
                         "branch_points": [int(v) for v in p.branch_points]},
            "tree": {"nodes": len(tree["nodes"]), "ends": ends,
                     "branches": len(tree["branches"])},
            "timings_ms": p.timings,
        }
        with open(os.path.join(folder, "report.json"), "w") as f:
            json.dump(report, f, indent=2)
        row.update(status="ok", vertices=len(p.vertices), triangles=len(p.faces), ends=ends)
    except Exception as e:  # recorded, the batch goes on
        row["error"] = str(e).splitlines()[0] if str(e) else type(e).__name__
    row["seconds"] = time.perf_counter() - start
    with open(os.path.join(folder, "result.json"), "w") as f:
        json.dump(row, f, indent=2)
    return row


def write_summary(path, rows):
    temporary = os.path.join(os.path.dirname(path), ".summary.csv.dask-tmp")
    with open(temporary, "w", newline="") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(COLUMNS)
        for row in rows:
            if row is not None:
                writer.writerow([row["name"], row["status"], row["vertices"], row["triangles"],
                                 row["ends"], f"{row['seconds']:.3f}", row["error"]])
    os.replace(temporary, path)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("inputs", nargs="+", help="mesh files or folders of them")
    parser.add_argument("--out", required=True, help="output folder")
    parser.add_argument("--scheduler", help="address of a running Dask scheduler")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="worker processes of the LocalCluster (without --scheduler)")
    parser.add_argument("--threads", type=int,
                        help="threads per mesh (default: 1 when the LocalCluster's workers fill "
                             "the cores, else the module's defaults)")
    args = parser.parse_args(argv)
    if args.workers < 1:
        parser.error("--workers must be at least 1")
    if args.threads is not None and args.threads < 0:
        parser.error("--threads must be at least 0")
    threads = args.threads
    if threads is None:
        threads = 1 if not args.scheduler and args.workers >= (os.cpu_count() or 1) else 0

    from distributed import Client, LocalCluster, as_completed

    paths = expand_inputs(args.inputs)
    if not paths:
        print("dask_batch: error: no input meshes", file=sys.stderr)
        return 1
    names = folder_names(paths)
    os.makedirs(args.out, exist_ok=True)
    rows = [None] * len(paths)
    todo = []
    for i, name in enumerate(names):
        try:
            with open(os.path.join(args.out, name, "result.json")) as f:
                done = json.load(f)
            if done.get("status") == "ok":
                rows[i] = done
                continue
        except (OSError, ValueError):
            pass
        todo.append(i)

    cluster = None
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        futures = {}
        for i in todo:
            future = client.submit(process_mesh, paths[i], os.path.join(args.out, names[i]),
                                   names[i], threads, pure=False, retries=0)
            futures[future] = i
        for future in as_completed(futures):
            i = futures[future]
            try:
                rows[i] = future.result()
            except Exception as e:  # the worker died on it (a crash, memory exhausted)
                rows[i] = {"name": names[i], "status": "failed", "vertices": 0,
                           "triangles": 0, "ends": 0, "seconds": 0.0,
                           "error": str(e).splitlines()[0] if str(e) else type(e).__name__}
                with open(os.path.join(args.out, names[i], "result.json"), "w") as f:
                    json.dump(rows[i], f, indent=2)
            write_summary(os.path.join(args.out, "summary.csv"), rows)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    write_summary(os.path.join(args.out, "summary.csv"), rows)
    failed = sum(1 for r in rows if r["status"] != "ok")
    print(f"dask_batch: {len(rows)} meshes, {len(rows) - failed} ok, {failed} failed; "
          f"{os.path.join(args.out, 'summary.csv')}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
