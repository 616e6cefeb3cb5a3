"""The task's terms at the plant's state, as a Drake system (eq. normal-control-torques).

The advancement law, the classifier and the controller all need terms of the
paper's eq. equations-of-motion at the same plant state (``task.TaskTerms``).
``TaskSpace`` computes them with its ``task`` (a ``task.Task``, e.g.
``frame_task.FrameTask``) on its own plant context, kept in a Drake cache
entry (as Drake's ``InverseDynamics`` does), and gives them on one output
port, cached by Drake: every system that reads it in one control step gets
the same value.
"""

from __future__ import annotations

from pydrake.common.value import AbstractValue
from pydrake.systems.framework import LeafSystem, ValueProducer

from .task import Task, TaskTerms


class TaskSpace(LeafSystem):
    """The task's terms at the plant's current state.

    ``task_terms`` is a ``TaskTerms`` value; ``twist`` is its ``xdot = J v``
    (``[angular; linear]``, 6). Both read only ``plant_state``
    (``[q; v]``, the plant's state output).

    .. pydrake_system::

        name: task_space
        input_ports:
        - plant_state
        output_ports:
        - task_terms
        - twist
    """

    def __init__(self, task: Task):
        super().__init__()
        plant = task.plant
        self._plant = plant
        self._task = task
        self._state = self.DeclareVectorInputPort(
            "plant_state", plant.num_multibody_states())
        state_ticket = {self._state.ticket()}
        # The plant context for the dynamics calls, per Context (Drake's
        # InverseDynamics keeps one the same way).
        self._plant_context = self.DeclareCacheEntry(
            "plant_context", ValueProducer(
                allocate=AbstractValue.Make(plant.CreateDefaultContext()).Clone,
                calc=self._set_plant_state),
            prerequisites_of_calc=state_ticket)
        self._terms = self.DeclareAbstractOutputPort(
            "task_terms", lambda: AbstractValue.Make(TaskTerms()),
            self._calc_terms, prerequisites_of_calc=state_ticket)
        self.DeclareVectorOutputPort("twist", 6, self._calc_twist,
                                     prerequisites_of_calc=state_ticket)

    @property
    def task(self) -> Task:
        return self._task

    def _set_plant_state(self, context, value):
        self._plant.SetPositionsAndVelocities(value.get_mutable_value(),
                                              self._state.Eval(context))

    def _calc_terms(self, context, value):
        value.set_value(self._task.calc(self._plant_context.Eval(context)))

    def _calc_twist(self, context, output):
        output.SetFromVector(self._terms.Eval(context).twist)
