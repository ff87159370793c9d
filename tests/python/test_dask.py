"""A real distributed engine: a Dask LocalCluster of 2 worker processes on loopback runs a
manifest's jobs through the module, one task per job, and writes the single-process bytes. The
same code runs against a multi-machine cluster with Client("tcp://scheduler:8786")."""
import filecmp
import json

import pytest

import meso

distributed = pytest.importorskip("distributed")


def run_manifest_on(client, manifest):
    """One task per manifest job; returns the files each wrote, in manifest order."""
    jobs = meso.read_manifest(str(manifest))
    futures = client.map(meso.run_job, jobs, pure=False)
    distributed.wait(futures, timeout=240)
    return client.gather(futures)


def test_local_cluster_matches_single_process(assets, meso_cli):
    jobs = []
    for i, f in enumerate(["central", "sobel", "scharr", "central"]):
        jobs.append({"command": "height2normal", "input": "height.png",
                     "output": f"dask/h{i}.png", "filter": f, "height-scale": 2 + i})
    for i, e in enumerate(["rgb16", "oct16", "rg8"]):
        jobs.append({"command": "convert", "input": "normal.png", "output": f"dask/c{i}.png",
                     "encoding": e})
    jobs.append({"command": "normal2height", "input": "normal.png", "output": "dask/n.png"})
    jobs.append({"command": "tangents", "input": "sphere.obj", "output": "dask/t.gltf"})
    (assets / "dask").mkdir()
    manifest = assets / "manifest.json"
    manifest.write_text(json.dumps({"jobs": jobs}))

    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  host="127.0.0.1", dashboard_address=None,
                                  worker_dashboard_address=None) as cluster, \
            distributed.Client(cluster, timeout=60) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        written = run_manifest_on(client, manifest)
    assert all(len(files) >= 1 for files in written)

    # The single-process run: the command line's batch, into its own folder.
    single = json.loads(manifest.read_text())
    for job in single["jobs"]:
        job["output"] = job["output"].replace("dask/", "single/")
    (assets / "single").mkdir()
    (assets / "single.json").write_text(json.dumps(single))
    meso_cli("batch", assets / "single.json")
    for job in jobs:
        name = job["output"].split("/")[1]
        assert filecmp.cmp(assets / "dask" / name, assets / "single" / name, shallow=False), name
