#!/usr/bin/env python3
"""Can a MoPICK base hold the bundled start with frictionless casters? (docs/simulation.md)

Statics of one base at the start of both bundled scenarios, standard library only:
    python3 docs/analysis/start_traction.py

The numbers are the bundled scenarios' (examples/mopick_scenario1.yaml, ..._scenario2.yaml):
every cable starts at 14.09 N, 10 degrees below horizontal (the least-norm tensions of the
start, printed by `mcdpr evaluate`), pulling at the exit point on the base axis 1.2 m up; the
base weighs 9 kg; the casters sit at the footprint's corners (+-0.15 m) and carry no friction
(issue 6); the drive wheels sit at (0, +-0.115 m) (wheel_separation 0.23 m).

For each direction of the pull in the base frame it finds, on a grid:
1. whether any non-negative share of the normal load over the six contacts balances the
   overturning moment (else the base tips whatever the friction);
2. the least friction coefficient of the drive wheels that holds the base: the wheels alone
   resist the horizontal pull, each within its own friction cone, with no net yaw moment (the
   cable acts on the base axis), and the wheel loads are any that item 1 allows (an ideal
   suspension).
The same statics, solved exactly, are in the library (include/mcdpr/wrench/traction.h) and in
`mcdpr evaluate`'s JSON report; this grid search answers from above (1.156 and 1.068 against the
exact 1.131 and 1.056) and is kept as an independent check of the derivation.
"""
import itertools
import math

TENSION, ANGLE, EXIT_HEIGHT, BASE_MASS, G = 14.09, math.radians(10), 1.2, 9.0, 9.81
CORNERS = [(0.15, 0.15), (-0.15, 0.15), (-0.15, -0.15), (0.15, -0.15)]
WHEEL_Y = 0.115
LOAD = BASE_MASS * G + TENSION * math.sin(ANGLE)  # N, on the floor
PULL = TENSION * math.cos(ANGLE)  # N, horizontal


def solve3(a, b):
    """x with a x = b for a 3 x 3 a (Cramer's rule), or None when singular."""
    def det(m):
        return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))
    d = det(a)
    if abs(d) < 1e-12:
        return None
    out = []
    for k in range(3):
        m = [row[:] for row in a]
        for i in range(3):
            m[i][k] = b[i]
        out.append(det(m) / d)
    return out


def corners_can_carry(load, moment_x, moment_y):
    """Non-negative corner loads with this sum and these first moments exist."""
    for drop in range(4):  # a vertex of the 1-D solution set has one corner unloaded
        idx = [i for i in range(4) if i != drop]
        x = solve3([[1, 1, 1], [CORNERS[i][0] for i in idx], [CORNERS[i][1] for i in idx]],
                   [load, moment_x, moment_y])
        if x is not None and min(x) >= -1e-9:
            return True
    return False


def least_friction(degrees, step=0.25):
    """Least wheel friction coefficient that holds the base, inf when it tips."""
    u = (math.cos(math.radians(degrees)), math.sin(math.radians(degrees)))
    # The ground reaction's first moment balances the pull's overturning moment.
    mx, my = PULL * EXIT_HEIGHT * u[0], PULL * EXIT_HEIGHT * u[1]
    # Yaw: the wheels lie on the base y axis, so their x forces are equal.
    fx, fy = -PULL * u[0] / 2, -PULL * u[1]
    best = math.inf
    loads = [step * i for i in range(1, int(40 / step))]
    for n1, n2 in itertools.product(loads, loads):
        if n1 + n2 > LOAD or not corners_can_carry(LOAD - n1 - n2, mx, my - WHEEL_Y * (n1 - n2)):
            continue
        lo, hi = min(0.0, fy), max(0.0, fy)
        for k in range(201):  # split of the y force between the wheels
            a = lo + (hi - lo) * k / 200
            best = min(best, max(math.hypot(fx, a) / n1, math.hypot(fx, fy - a) / n2))
    return best


if __name__ == "__main__":
    print(f"load on the floor {LOAD:.2f} N, horizontal pull {PULL:.2f} N")
    results = []
    for tenth in range(300, 601, 5):
        degrees = tenth / 10
        mu = least_friction(degrees)
        results.append((mu, degrees))
        print(f"pull at {degrees:4.1f} deg in the base frame: " +
              ("tips" if math.isinf(mu) else f"wheel friction coefficient >= {mu:.3f}"))
    mu, degrees = min(results)
    print(f"least over every heading: {mu:.3f} at {degrees:.1f} deg")
