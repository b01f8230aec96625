"""A workspace study: for platform heights from 0.4 to 1.4 m, where over the floor the platform
is wrench feasible (mu >= 0) with the bases at their start positions and headings.

Run from the repository: PYTHONPATH=build/python python3 examples/python/workspace_height.py
"""
import os

import numpy as np

import mcdpr

HERE = os.path.dirname(os.path.abspath(__file__))
scenario = mcdpr.load_scenario(os.path.join(HERE, "..", "mopick_scenario1.yaml"))
start = scenario.start
corners = start["bases"]
x = np.linspace(corners[:, 0].min(), corners[:, 0].max(), 81)
y = np.linspace(corners[:, 1].min(), corners[:, 1].max(), 81)
gx, gy = np.meshgrid(x, y)
n = gx.size
bases = np.broadcast_to(start["bases"], (n,) + start["bases"].shape)
headings = np.broadcast_to(start["headings"], (n,) + start["headings"].shape)
print(" z (m)  feasible  x range (m)     y range (m)     best mu (N)")
for z in np.arange(0.4, 1.41, 0.1):
    platform = np.column_stack([gx.ravel(), gy.ravel(), np.full(n, z)])
    mu = mcdpr.capacity_margin(scenario, platform, bases, headings)
    ok = mu >= 0
    if ok.any():
        px, py = platform[ok, 0], platform[ok, 1]
        print(f"{z:5.2f}  {ok.mean():7.1%}  {px.min():5.2f}..{px.max():5.2f}    "
              f"{py.min():5.2f}..{py.max():5.2f}    {mu.max():7.3f}")
    else:
        print(f"{z:5.2f}  {0:7.1%}  (none)                          {mu.max():7.3f}")
