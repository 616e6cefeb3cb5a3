"""The paper's method on any plant and task frame (knows no robot, no YAML).

One module per concept: ``config`` (its settings), ``path`` (``x_d(psi)``),
``reference`` (eq. trajectory-first/second-derivative), ``task_space`` (the
dynamics terms), ``classifier`` (Wrench Classification), ``laws`` and
``advancement`` (eq. update-rule and the psi integrator), ``rotations``
(SO(3)), ``controller`` (eq. normal-control-torques-compact), ``impedance``
(a baseline), ``com_task`` and ``minimum_jerk`` (a centre of mass on a
floating base and its path), ``momentum_controller`` (whole-body balance),
and ``trajectory_advancement`` (``AddTrajectoryAdvancement``, which wires
them).
"""
