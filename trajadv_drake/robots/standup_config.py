"""The stand-up's own scenario section, ``standup`` (``model.robot: icub``).

Its own module, without postponed annotations: Drake's ``yaml_load_typed``
reads a dataclass field's type as declared.
"""

from dataclasses import dataclass

from ..common.settings import setting
from .icub_seated import DEFAULT_SEAT_HEIGHT
from .icub_standup import MU, SEAT_RANGE


@dataclass
class StandupConfig:
    """The whole-body iCub's stand-up, a scenario's ``standup`` section (``model.robot: icub``).

    The robot sits on a seat ``seat_height`` high, balances until ``start``,
    then leans, lets the seat go and rises along the plan's phases, planned
    to stand at ``start + rise_time`` (``icub_standup.Phases.of``; ``phases``
    gives the three phases' durations, else they share ``rise_time``). The seat
    is released on the feet's measured load (``seat_off_load``, at least
    ``seat_off_dwell`` into the lean), or at the plan's seat-off at the
    latest, and unloaded over ``unload_time`` (``contact_switch``). ``reflected_inertia`` is each
    joint's motor inertia seen at the joint, none in the model.
    """

    seat_height: float = setting(
        DEFAULT_SEAT_HEIGHT, unit="m", doc="the seat's top above "
        "the ground", low=SEAT_RANGE[0], high=SEAT_RANGE[1])
    start: float = setting(1.0, unit="s", doc="when the robot starts to "
                           "lean forward", low=0.0, low_open=True)
    rise_time: float = setting(6.5, unit="s", doc="from start to standing",
                               low=1.0)
    seat_off_load: float = setting(
        190.0, unit="N", doc="the feet's measured vertical load that starts "
        "the seat's release (0.6 of the weight; the authors' real robot: "
        "75 + 75 N)", low=0.0)
    seat_off_dwell: float = setting(
        1.5, unit="s", doc="the least time from the lean's start to the "
        "seat's release (the authors' 1.5 s in their state 2)", low=0.0)
    unload_time: float = setting(
        0.5, unit="s", doc="the seat's load passes to the feet over this "
        "time after its release starts", low=0.0)
    phases: list[float] = setting(
        unit="s", doc="the lean's, the weight transfer's and the rise's "
        "durations (empty: 2.5, 1 and 3 of every 6.5 s of rise_time)",
        default_factory=list, low=0.0, low_open=True,
        items="durations [lean, transfer, rise]",
        rule="empty, or three summing to rise_time")
    friction: float = setting(
        MU, unit="-", doc="the controller's friction coefficient at the soles "
        "and thighs (the scene's is 1; the authors' real robot's 0.2)",
        low=0.0, low_open=True)
    reflected_inertia: float = setting(
        0.0, unit="kg m^2", doc="each joint's motor inertia seen at the "
        "joint (none in the model)", low=0.0)
