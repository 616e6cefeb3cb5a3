# The whole-body iCub's stand-up with the authors' real-robot configuration
# (iCubGenova04, the 2 May 2019 logs of Yeshasvitvs/whole-body-controllers,
# branch andy_standup, initStateMachineStandup.m and stateMachineStandup.m), in
# this project's keys; docs/standup.md says where it differs from
# scenarios/standup.yaml and why. The authors' plan has no psi: with no helper
# psi = t here too.
duration: 12.0
psi_dot_upper: 2.5
control_period: 0.01   # Config.Ts
model:
  robot: icub
standup:
  seat_height: 0.2075  # their chair's top
  start: 3.0           # Sm.tBalancing: state 1 until 3 s
  rise_time: 5.5       # state 2 at 3.0 s to standing, as their CoM's rise takes
  seat_off_load: 150.0 # state 2 to 3: the feet's F_z > 75 + 75 N ...
  seat_off_dwell: 1.5  # ... at least 1.5 s into state 2
  unload_time: 0.5     # Sm.smoothingTimeCoM, their state 3's smoothing
  friction: 0.2        # forceFrictionCoefficient
controller:
  momentum:
    kp_com: 50.0       # Gain.KP_COM, every state
    # Their Gain.KD_COM is 0 (2 sqrt(KP) * 0): the real robot's joint friction
    # damps the CoM. Here, with none, it then rings and ends 13 mm from the
    # standing CoM with a CoP on the sole's edge; this is the project's
    # critically damped 2 sqrt(KP).
    kd_com: 14.142
    kd_angular: 2.828  # Gain.KD_AngularMomentum = 2 sqrt(2)
    ki_angular: 2.0    # Gain.KP_AngularMomentum
    torque_limit: 34.0 # Sat.torque
    pinv_damping: 0.07 # Reg.pinvDamp
