control_period: 0.01
psi_dot_upper: 10.0
psi_dot_lower: 1.0
law: paper
regularization: 0.0001
authors_regularization: 0.0001
psi_ddot_time_constant: 0.05
phase_stopping_gain: 100000.0
advance_only_when_assistive: true
alpha_min: 0.1
psi_ddot_cutoff: 0.0
duration: 60.0
plant_time_step: 0.001
reference:
  kind: sinusoid
  axis: x
  amplitude: 0.05
  frequency: 0.1
  points: []
  times: []
  orientations: []
wrenches:
- start: 30.0
  duration: .inf
  wrench: [10.0, 0.0, 0.0, 0.0, 0.0, 0.0]
  ramp: 0.5
human:
  model: scripted
  recording: ''
  stiffness: 500.0
  damping: 20.0
  speed: 1.5
  offset: [0.0, 0.0, 0.0]
  offset_time: 1.0
  start: 8.0
  duration: 2.0
sensor:
  kind: ft
  noise_std: [0.2, 0.2, 0.2, 0.005, 0.005, 0.005]
  bias: [0.1, -0.1, 0.1, 0.002, -0.002, 0.002]
  cutoff: 20.0
  compensation: full
  dropouts: []
controller:
  mode: advancement
  kp_linear: [400.0, 400.0, 400.0]
  kp_angular: [400.0, 400.0, 400.0]
  kd_linear: [40.0, 40.0, 40.0]
  kd_angular: [40.0, 40.0, 40.0]
  torque_limit: 20.0
  task: pose
  pinv_damping: 1.0e-06
  posture_kp: 50.0
  posture_kd: 5.0
model:
  robot: leg
  home: []
seed: 0
tracking_error_warning: 0.05
