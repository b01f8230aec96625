# SPDX-License-Identifier: BSD-3-Clause
"""mu of 100 000 configurations of scenario 1 from Python (mcdpr.capacity_margin), median of 5
calls; compare with bench_wrench's BM_CapacityMarginScenario1Batch, the same draw in C++.
Run: PYTHONPATH=build/python python3 benchmarks/bench_python.py"""
import os
import statistics
import time

import numpy as np

import mcdpr

HERE = os.path.dirname(os.path.abspath(__file__))
s = mcdpr.load_scenario(os.path.join(HERE, "..", "examples", "mopick_scenario1.yaml"))
rng = np.random.default_rng(0)
n = 100_000
platform = np.column_stack([rng.uniform(1, 2, n), rng.uniform(1, 2, n), rng.uniform(0.5, 1.2, n)])
bases = platform[:, None, :2] + rng.uniform(-1.5, 1.5, (n, s.num_bases, 2))
headings = rng.uniform(-np.pi, np.pi, (n, s.num_bases))
times = []
for _ in range(5):
    begin = time.perf_counter()
    mcdpr.capacity_margin(s, platform, bases, headings)
    times.append(time.perf_counter() - begin)
median = statistics.median(times)
print("median %.1f ms for %d configurations: %.0f ns each" % (median * 1e3, n, median / n * 1e9))
