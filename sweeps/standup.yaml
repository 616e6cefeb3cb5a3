# The whole-body stand-up (scenarios/standup.yaml) over the seat's height,
# from the lowest the legs stand up from to the highest the feet reach
# (standup.seat_height's range; 0.20 m is the default), and over the pace:
# the default 6.5 s from the lean to standing and four faster rises. 4 x 5 = 20
# cases of 10 s; a case is stable when it stood up.
#   trajadv sweep sweeps/standup.yaml --out out/standup-sweep
base: ../scenarios/standup.yaml
grid:
  standup.seat_height: [0.17, 0.185, 0.2, 0.215]   # m
  standup.rise_time: [6.5, 5.0, 3.5, 2.5, 1.5]     # s, from standup.start
