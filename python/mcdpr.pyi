# SPDX-License-Identifier: BSD-3-Clause
# Type stubs of the mcdpr module (python/mcdpr_python.cpp). SI units, frame F0.
from typing import Callable, Optional

import numpy as np
import numpy.typing as npt

class ScenarioError(ValueError): ...
class FileError(OSError): ...

class Scenario:
    @property
    def name(self) -> str: ...
    @property
    def num_bases(self) -> int: ...
    @property
    def steps(self) -> int: ...
    @property
    def dt(self) -> float: ...
    @property
    def start(self) -> dict[str, np.ndarray]: ...  # platform (3,), bases (p, 2), headings (p,)

def load_scenario(path: str) -> Scenario: ...
def scenario_from_dict(scenario: dict) -> Scenario: ...
def capacity_margin(
    scenario: Scenario,
    platform: npt.ArrayLike,  # (n, 3) m
    bases: npt.ArrayLike,  # (n, p, 2) m
    headings: Optional[npt.ArrayLike] = None,  # (n, p) rad
) -> npt.NDArray[np.float64]: ...  # (n,) N
def evaluate(
    scenario: Scenario,
    platform: npt.ArrayLike,
    bases: npt.ArrayLike,
    headings: Optional[npt.ArrayLike] = None,
) -> dict[str, np.ndarray]: ...  # mu, facet, feasible, tensions, tension_intervals, tipping_moments

class Plan:
    @property
    def status(self) -> str: ...  # optimal, feasible, infeasible, failed
    @property
    def objective(self) -> float: ...
    @property
    def planner(self) -> str: ...
    @property
    def initial_guess(self) -> str: ...
    @property
    def dt(self) -> float: ...
    @property
    def nodes(self) -> dict[str, np.ndarray]: ...  # platform (N, 3), bases (N, p, 2), headings (N, p)
    @property
    def mu(self) -> npt.NDArray[np.float64]: ...  # (N,) N
    @property
    def tensions(self) -> npt.NDArray[np.float64]: ...  # (N, p) N, NaN where none
    @property
    def solver(self) -> dict: ...
    @property
    def violations(self) -> list[str]: ...
    @property
    def motion_violations(self) -> list[str]: ...
    @property
    def motion(self) -> dict[str, np.ndarray]: ...
    def write(self, dir: str, plots: bool = True) -> None: ...

def simulate(plan: Plan) -> dict: ...  # when built with MuJoCo

def plan(
    scenario: Scenario,
    *,
    planner: str = "transcription",
    formulation: str = "drive",
    starts: int = 0,
    threads: int = 0,
    time_limit: float = 0.0,
    max_iterations: int = 3000,
    tolerance: float = 1e-8,
    repairs: int = 12,
    refinements: int = 0,
    rate: float = 100.0,
    progress: Optional[Callable[[int, float, float, float], Optional[bool]]] = None,
) -> Plan: ...
