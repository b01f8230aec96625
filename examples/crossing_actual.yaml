# How a person really crosses scenario 1's room (mopick_scenario1.yaml, whose plan expects no
# one): at t = 16-28 s, while base M3 passes there. `mcdpr simulate --actual-obstacles` reads only
# this file's moving obstacles (docs/replanning.md).
format: mcdpr-scenario/1
name: mopick_scenario1_crossing_actual

robot:
  gravity: 9.81
  platform:
    mass: 1.0                 # kg, point-mass moving platform P
  cables:
    tension_min: 0.0          # N, lower tension bound (paper: null)
    tension_max: 15.0         # N, Dynamixel MX-64AT winches
    length_min: 0.3           # m, Eq. (16)
    length_max: 2.5           # m, Eq. (16)
  base_defaults:              # applies to every base unless overridden there
    exit_height: 1.2          # m, cable exit point A_j lies on the base z axis
    radius: 0.25              # m, collision radius used to inflate obstacles
    mass: 9.0                 # kg, whole mobile base (Turtlebot + frame + winch)
    cog: [0.0, 0.0, 0.35]     # m, centre of gravity g_j in the base frame
    footprint:                # wheel-ground contact points C_oj in the base frame,
      - [0.15, -0.15]         # counter-clockwise, z = 0
      - [0.15, 0.15]
      - [-0.15, 0.15]
      - [-0.15, -0.15]
    wheel_radius: 0.035       # m, motorized wheels (Kobuki)
    wheel_separation: 0.23    # m, distance between the two motorized wheels
    max_wheel_speed: 20.0     # rad/s
    max_wheel_acceleration: 25.0  # rad/s^2 (0.875 m/s^2 at the rim)
    wheel_friction: 0.8       # drive wheels on the floor; the casters roll freely
  bases:                      # M_j carries cable C_j; start = reference point O_bj
    - {name: M1, start: [0.4, 1.2]}
    - {name: M2, start: [2.0, 1.2]}
    - {name: M3, start: [2.0, 2.8]}
    - {name: M4, start: [0.4, 2.8]}
  min_base_distance: 0.7      # m, d_min of Eq. (17)

environment:
  floor: {x: [0.0, 7.0], y: [0.0, 5.0]}   # where base reference points may go
  safety_margin: 0.05         # m, added to every inflation
  tables:                     # boxes standing on the floor; bases must not enter
    - {name: T1, center: [2.8, 2.0], size: [0.6, 0.6], height: 0.75}
    - {name: T2, center: [5.4, 3.4], size: [0.8, 0.6], height: 0.75}
  obstacles:                  # vertical cylinders standing on the floor
    - {name: crate_a, center: [3.9, 2.0], radius: 0.30, height: 0.5}
    - {name: crate_b, center: [4.2, 3.9], radius: 0.25, height: 0.5}
    - {name: drum_c, center: [4.6, 0.8], radius: 0.25, height: 0.6}
  moving_obstacles:           # vertical cylinders moving along [t, x, y] points (s, m)
    - {name: person, radius: 0.25, height: 1.8, path: [[16.0, 6.7, 5.5], [28.0, 6.7, -0.5]]}

task:
  start: [1.2, 2.0, 0.8]      # m, initial platform position p_1 (cables 19.5 deg above horizontal, 7.4 N each: the bases hold it)
  dt: 0.75                    # s, Euler step of Eq. (11)
  steps: 47                   # N: x_1 is the start, x_N the end
  waypoints:                  # Eq. (14): p at step i must equal position
    - {name: P1, step: 8, position: [2.8, 2.0, 0.85]}
    - {name: P2, step: 32, position: [5.4, 3.4, 0.85]}
    - {name: P3, step: 47, position: [6.0, 1.6, 1.0]}
  required_wrench:            # RWS: the platform weight, plus +/- this box (N)
    disturbance: [0.0, 0.0, 0.0]

planner:
  weights: {capacity_margin: 0.4, base_motion: 0.6}   # k1, k2 of Eq. (13)
  max_speed: {platform: 0.4, base: 0.4}               # m/s, |x_dot| per axis, Eq. (19)
  platform_z: [0.5, 1.15]                             # m, bounds on p_z, Eq. (19)
