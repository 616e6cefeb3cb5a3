# Stability and advancement over the push (size and direction), psi_dot_upper
# and the advancement law's regularization: 3 x 3 x 7 x 14 = 882 cases.
#   trajadv sweep sweeps/stability.yaml --out out/stability
# The base is Table I's setting (trajadv reproduce): the paper's reference,
# the assumed realistic F/T sensor, one 0.75 s push at t = 8 s, when the
# reference has just started moving in +x (until psi = 12.5 s). The run ends
# 1.25 s after the push, when the lead it gave is kept for good.
base:
  duration: 10.0
  sensor:
    noise_std: [0.2, 0.2, 0.2, 0.005, 0.005, 0.005]
    bias: [0.1, -0.1, 0.1, 0.002, -0.002, 0.002]
    cutoff: 20.0
  wrenches:
  - {start: 8.0, duration: 0.75, wrench: [10, 0, 0, 0, 0, 0]}
grid:
  psi_dot_upper: [2.5, 5, 10]
  regularization: [1.0e-5, 1.0e-4, 1.0e-3]   # m^2; 1e-4 is the default
polar:
  key: wrenches[0].wrench                    # the push force [fx, fy, fz], N
  magnitude: [1, 2, 5, 10, 20, 30, 50]
  # PLANE:DEGREES from the plane's first axis toward its second: xy:0 is +x
  # (the reference's direction of motion), xy:90 +y (left), xz:90 +z (up).
  direction: [xy:0, xy:45, xy:90, xy:135, xy:180, xy:225, xy:270, xy:315,
              xz:45, xz:90, xz:135, xz:225, xz:270, xz:315]
# An assistive push moves the foot ahead on purpose (about 1.6 mm per N along
# +x), so the reproduction's 2 cm bound (the default) would call every push
# over 12 N unstable. Here a case is stable if the foot stays within twice
# the reference's amplitude and V within 0.5 kp e^2 of that error (kp = 400).
stability:
  max_tracking_error_m: 0.1
  max_lyapunov: 2.0
