# iCub's right arm (chest welded) picks at its home pose, lifts over to a
# place pose 8 cm to its left, and brings the hand back through the same
# lift: pick (psi = 0) -> lift (1.5 s) -> place (3 s) -> lift (4.5 s) ->
# pick (6 s, the goal). The hand's orientation is held (6D pose task on 7
# joints: the null-space posture task keeps the arm near home).
# A person helps on the way: a 3 N push to the left from t = 0.5 s.
# The arm's F/T sensor is in the upper arm (r_arm_ft_sensor); the wrench at
# the hand is estimated with the five distal links' dynamics compensated.
duration: 8.0
model:
  robot: arm
reference:
  kind: via_points
  points:       # m, from the hand's home position, world axes (x forward, y left, z up)
  - [0.0, 0.04, 0.05]
  - [0.0, 0.08, 0.0]
  - [0.0, 0.04, 0.05]
  - [0.0, 0.0, 0.0]
  times: [1.5, 3.0, 4.5, 6.0]   # psi (s) at each point
wrenches:
- start: 0.5
  duration: 0.75
  wrench: [0.0, 3.0, 0.0, 0.0, 0.0, 0.0]
