# The whole-body iCub stands up from a seat under momentum-based control
# (the icub robot entry, robots/icub_standup_world.py). The CoM follows the
# method's reference (a CoM task of trajectory advancement): balance until
# standup.start, lean forward over the
# feet, let the seat go, rise, stand at standup.start + standup.rise_time.
# psi_dot_upper is the authors' 2.5: with no helper the hands read zero and
# psi = t; a pull along the motion (trajadv live's Help) lets it rise sooner.
duration: 10.0
psi_dot_upper: 2.5
control_period: 0.01
model:
  robot: icub
standup:
  seat_height: 0.20
  start: 1.0
  rise_time: 6.5
  reflected_inertia: 0.0
