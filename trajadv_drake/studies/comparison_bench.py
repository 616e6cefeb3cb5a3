"""The bench of ``trajadv compare``: the field's answers to a person at the robot.

Eight controllers (``VARIANTS``): the paper's law, the same law two-sided
(``psi_dot_lower`` = ``TWO_SIDED_LOWER``: a person holding the robot back
slows it), the authors' law, the Remark's psi_ddot law, phase stopping (the
dynamical-movement-primitive answer, which only slows), all with the
paper's controller; and on the time-parametrized reference
(``controller.mode``) trajectory deformation (Losey and O'Malley's: the
force deforms the next second of the trajectory, tracked by the impedance),
``time`` (the feedback linearization, which rejects the push) and
``impedance`` (which yields to it). Each meets four people (``HUMANS``):
Table I's push (a), 10 N along +x for 0.75 s from t = 8 s, whose force is
fixed in advance, and three spring humans (``human.model: spring``) who from
t = 8 s for 2 s pull the foot towards the path run 1.5 times faster
(``faster``), run at half speed (``slower``) or displaced 2 cm sideways
(``offset``), so that their force depends on how the robot responds. Every
run has the reproduction's sensor noise (``batch.run_all``).
"""

from __future__ import annotations

import dataclasses

from ..method.core.laws import LAWS
from ..runs.scenario import HumanConfig, Scenario, WrenchPulse
from .paper import PUSH_START, REALISTIC_SENSOR, TABLE_DURATION, TABLE_I

# name: (law, controller.mode): every registered law with the paper's
# controller (the paper's also two-sided), then the baselines; a mode other
# than advancement has no law in effect (psi = t).
VARIANTS = {
    "paper": ("paper", "advancement"),
    "paper_two_sided": ("paper", "advancement"),
    **{law: (law, "advancement") for law in LAWS if law != "paper"},
    "deformation": ("paper", "deformation"),
    "time": ("paper", "time"),
    "impedance": ("paper", "impedance"),
}
# The two-sided law's psi_dot_lower: room below the slower person's 0.5.
TWO_SIDED_LOWER = 0.25
LOWER = {"paper_two_sided": TWO_SIDED_LOWER}
HUMANS = ("a", "faster", "slower", "offset")
SPRING = HumanConfig(model="spring", start=PUSH_START, duration=2.0)
SLOWER = HumanConfig(model="spring", start=PUSH_START, duration=2.0, speed=0.5)
OFFSET = HumanConfig(model="spring", start=PUSH_START, duration=2.0, speed=1.0,
                     offset=[0.0, 0.02, 0.0], offset_time=0.5)
SPRING_HUMANS = {"faster": SPRING, "slower": SLOWER, "offset": OFFSET}


def run_name(variant: str, human: str) -> str:
    return f"{variant}_{human}"


def compare_scenarios(base: Scenario | None = None,
                      duration: float = TABLE_DURATION) -> dict[str, Scenario]:
    """Every variant with every human, ``duration`` s each.

    ``base`` gives the other settings; by default the paper's (the
    assumed realistic sensor noise).
    """
    base = base or Scenario(sensor=REALISTIC_SENSOR)
    push_a = [WrenchPulse(start=PUSH_START, duration=0.75,
                          wrench=[float(f) for f in TABLE_I["a"][0]])]
    humans = {"a": dict(wrenches=push_a, human=HumanConfig())} | {
        name: dict(wrenches=[], human=person)
        for name, person in SPRING_HUMANS.items()}
    runs = {}
    for human, pushes in humans.items():
        for variant, (law, mode) in VARIANTS.items():
            runs[run_name(variant, human)] = dataclasses.replace(
                base, duration=duration, law=law,
                psi_dot_lower=LOWER.get(variant, base.psi_dot_lower),
                controller=dataclasses.replace(base.controller, mode=mode),
                **pushes)
    return runs


# What each spring person pulls for, in words (figure titles, serves.md).
WANTS = {"faster": f"the path {SPRING.speed:g} times as fast",
         "slower": f"the path at {SLOWER.speed:g} times its speed",
         "offset": f"the path {OFFSET.offset[1] * 100:g} cm to the side (y)"}
