"""
A sweep on a Dask cluster
=========================

The same sweep on a local Dask cluster of two workers and in this process: the points are
identical, bit for bit (docs/sweeps.md).
"""

import matplotlib.pyplot as plt
import numpy as np
import qvm_rs
from dask.distributed import Client, LocalCluster

grid = {"bs": np.linspace(0.0, 5000.0, 12)}
with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, \
        Client(cluster) as client:
    on_dask = qvm_rs.sweep(grid, ["f"], system="active", client=client, chunk_size=4)
local = qvm_rs.sweep(grid, ["f"], system="active")
assert np.array_equal(on_dask["f"], local["f"])
fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
ax.plot(local["bs"], local["f"], "o-", label="this process")
ax.plot(on_dask["bs"], on_dask["f"], "x", color="C3", label="2 Dask workers")
ax.set(xlabel="b_s (N s/m)", ylabel="objective f", title="the skyhook's b_s, active, double bump")
ax.legend()
