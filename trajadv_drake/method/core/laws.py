"""The advancement laws: how psi_dot follows from the task's motion.

Each law is one registered class (``register``): its settings (keys of the
method's settings, declared here and nowhere else), its equation in its
docstring, and its rate, a small pure function of the quantities at one
control step. ``advancement.Advancement`` applies the law it is built with
while its gate is open (``Law.gated``), and ``psi_dot = 1`` otherwise;
``LAWS`` is the registry by name (a scenario's ``law``), read whenever a
setting is checked: a law registered from a module of one's own (a
scenario's ``plugins``) is a ``law`` and its settings keys like these.

- ``paper``, ``PaperLaw``, ``advancement_rate``: eq. update-rule, the twist
  projected on ``d_psi x_d``.
- ``authors``, ``AuthorsLaw``, ``authors_rate``: the law of the authors'
  Simulink model as we read it, the twist projected on the wrench's task
  acceleration ``Omega f``.
- ``psi_ddot``, ``PsiDdotLaw``, ``psi_ddot_rate``: the paper's Remark, an
  update rule for psi_ddot (psi_dot driven towards eq. update-rule's value),
  psi from double integration.
- ``phase_stopping``, ``PhaseStoppingLaw``, ``phase_stopping_rate``: the
  dynamical-movement-primitive answer, the phase slowed by the tracking
  error (it only ever slows).

Two-sided advancement (``psi_dot_lower < 1``): the classifier lets a
hindering push through too (``classifier``), and while it acts the rate is
``Law.hindering``, for the paper's laws ``hindering_rate``, the
least-squares rate of eq. update-rule unregularized and clamped to
``[psi_dot_lower, 1]`` (a helpful push keeps the paper's laws, clamped to
``[1, psi_dot_upper]``). The Proposition's premise for ``alpha < 0`` is the
mirror of eq. sdot-condition, ``psi_dot <= xdot^T d_psi x_d / ||d_psi
x_d||^2`` (``dV/dt = -xdot~^T K_D xdot~ + alpha xdot~^T xdot_d /
||xdot_d||`` needs ``xdot~^T xdot_d >= 0`` there). ``hindering_rate`` meets
it wherever neither of two things holds: its clamp at ``psi_dot_lower`` is
active (the frame held back below ``psi_dot_lower`` times the path's speed,
or pushed backwards), as the one-sided law's premise fails at
``psi_dot_upper``; or the path is within its turning-point band, ``||d_psi
x_d||^2 <= reg``, where it gives 1.
"""

from __future__ import annotations

import math
from typing import ClassVar

import numpy as np

from ...common.errors import InputError
from ...common.settings import setting


def advancement_rate(xdot, d_psi_xd, *, psi_dot_upper: float,
                     regularization: float, psi_dot_lower: float = 1.0
                     ) -> float:
    """Eq. update-rule with the regularization ``reg`` in the denominator.

    ``psi_dot = min{psi_dot_upper, max{psi_dot_lower, xdot^T d_psi x_d / (||d_psi x_d||^2 + reg)}}``
    (the paper's ``psi_dot_lower`` is 1).

    The paper's law has ``reg = 0``. It is 0/0 at the path's turning points,
    where ``d_psi x_d -> 0``, so any tracking error or sensor noise there
    drives psi_dot to its upper bound. The paper's real-robot runs mention "a
    regularization parameter"; here it is ``reg`` (m^2 for a position path,
    since ``d_psi x_d`` is in m per unit psi). With the frame on the
    reference, ``xdot = d_psi x_d psi_dot`` and the ratio is
    ``psi_dot * r / (r + reg)`` with ``r = ||d_psi x_d||^2``: the
    regularization makes advancement decay back to ``psi = t`` once the push
    is gone, at a rate set by ``reg / r``.

    Returns 1 where the denominator vanishes (``reg = 0`` at a turning point).
    """
    denominator = float(d_psi_xd @ d_psi_xd) + regularization
    if denominator <= 0.0:
        return 1.0
    ratio = float(xdot @ d_psi_xd) / denominator
    return min(psi_dot_upper, max(psi_dot_lower, ratio))


def hindering_rate(xdot, d_psi_xd, *, psi_dot_lower: float, band: float
                   ) -> float:
    """The rate under a hindering push: ``min{1, max{psi_dot_lower, xdot^T d / ||d||^2}}``.

    ``d = d_psi x_d``. No regularization in the ratio: the paper's,
    ``xdot^T d / (||d||^2 + reg)``, is ``psi_dot r / (r + reg)`` on the path
    (``r = ||d||^2``), below 1 wherever the path is slow, so every step on
    which sensor noise opens the gate would slow the task for nobody (0.7 s
    in 8 s of the reproduction's noise, at ``reg = 1e-4 m^2``). Instead, the
    ratio is not taken where it is ill-conditioned: within the turning-point
    band ``r <= band`` (the regularization's own scale) the rate is 1.
    """
    r = float(d_psi_xd @ d_psi_xd)
    if r <= band:
        return 1.0
    return min(1.0, max(psi_dot_lower, float(xdot @ d_psi_xd) / r))


def authors_rate(xdot, d_psi_xd, omega_f, *, psi_dot_upper: float,
                 regularization: float, psi_dot_lower: float = 1.0) -> float:
    """The authors' law: the twist and the reference matched along ``Omega f``.

    ``psi_dot = min{psi_dot_upper, max{psi_dot_lower, r}}``,
    ``r = (xdot^T a)(xdot_d^T a) / ((xdot_d^T a)^2 + eps)``

    with ``a = Omega f`` (6, ``task_terms.Omega`` times the measured wrench:
    the task acceleration the wrench causes, as the classifier computes it),
    ``eps`` the ``regularization`` and ``xdot_d = d_psi x_d(psi)``, the
    reference velocity at ``psi_dot = 1`` (the time-parametrized reference at
    the current psi). All 6-vectors ``[angular; linear]``, world.

    Derivation. Eq. update-rule is the least-squares rate,
    ``argmin ||xdot - d_psi x_d psi_dot||^2``: the reference velocity
    ``d_psi x_d psi_dot`` matches the twist along ``d_psi x_d``. The authors'
    model matches them along ``a`` instead: ``a^T (xdot - d_psi x_d psi_dot) = 0``
    gives ``psi_dot = xdot^T a / (d_psi x_d^T a)``, the rate at which the
    reference moves as fast as the frame in the direction the human
    accelerates it. The formula above is that ratio with a Tikhonov-regularized
    division, ``n d / (d^2 + eps)``: equal to ``n / d`` for ``d^2 >> eps`` and
    going to 0 (so ``psi_dot = 1``) when the wrench accelerates the frame
    across the path, ``d = xdot_d^T a -> 0``, instead of dividing by zero.
    ``eps`` is in ``(m/s * m/s^2)^2`` for a position path.

    Why ``xdot_d`` at ``psi_dot = 1``: then the ratio is psi_dot itself, an
    absolute rate that the bounds ``[1, psi_dot_upper]`` apply to, as in eq.
    update-rule. The reference's own ``xdot_d = d_psi x_d psi_dot`` (the
    previous step's psi_dot) would make it the ratio of the new rate to the
    previous one, so the clamp at 1 would stop any lead from being held, and
    the law would feed back on its own last output.

    Returns 1 where the denominator vanishes (``eps = 0`` and ``a`` across
    the path) and where ``a`` is not finite (a sensor dropout: no push).
    """
    along = float(d_psi_xd @ omega_f)
    if not math.isfinite(along):
        return 1.0
    denominator = along * along + regularization
    if denominator <= 0.0:
        return 1.0
    ratio = float(xdot @ omega_f) * along / denominator
    return min(psi_dot_upper, max(psi_dot_lower, ratio))


def psi_ddot_rate(psi_dot: float, target: float, *, time_constant: float,
                  period: float) -> float:
    """The Remark's law: psi_ddot driving psi_dot towards ``target``.

    ``psi_ddot = (target - psi_dot) / T`` (``T`` the ``time_constant``, s),
    with ``target`` eq. update-rule's value (``advancement_rate``, or 1 while
    the gate is closed). Over one control period ``h`` it is integrated
    exactly with the target held, ``psi_dot_{k+1} = target + (psi_dot_k -
    target) exp(-h / T)``, so the psi_ddot applied over the period is

    ``psi_ddot = (target - psi_dot) (1 - exp(-h / T)) / h``,

    which tends to ``(target - psi_dot) / T`` for ``h << T`` and is stable
    for any ``T > 0``. ``psi_dot_{k+1}`` is a convex combination of values in
    ``[psi_dot_lower, psi_dot_upper]``, so it stays there with no clamp.
    """
    return (target - psi_dot) * -math.expm1(-period / time_constant) / period


def phase_stopping_rate(error, *, gain: float) -> float:
    """Phase stopping: ``psi_dot = 1 / (1 + k ||x - x_d||^2)``.

    Ijspeert et al., "Dynamical movement primitives", Neural Computation 25
    (2013), the phase of a movement primitive slowed by the tracking error,
    ``tau xdot = -alpha_x x / (1 + alpha_px ||y~ - y||^2)`` (pydmps'
    ``error_coupling``), with the phase's rate ``psi_dot`` for ``xdot / (-alpha_x
    x / tau)``: 1 on the path, towards 0 as the person holds the frame off it.
    ``error`` is ``p_WF - p_WD`` (3, m), ``k`` the ``gain`` (m^-2). The rate
    is in ``(0, 1]``: it only ever slows.
    """
    return 1.0 / (1.0 + gain * float(error @ error))


class Step:
    """What a law reads at one control step.

    ``lower`` and ``upper``: the clamp in effect; ``regularization``: eq.
    update-rule's; ``own``: the law's own settings, in the order of
    ``Law.settings``. ``xdot`` and ``d_psi_x_d`` (6, ``[angular; linear]``)
    and ``omega_f()``, ``terms()`` and ``x_d()`` are the inputs, and
    ``position_error()`` ``p_WF - p_WD`` (3), each evaluated when read
    (``ports`` has their ``Eval``s), so a law reads only what it uses. The
    6-vectors and the position error are zero on the rows the task does
    not constrain (``advancement.Advancement``).
    """

    __slots__ = ("_ports", "_context", "lower", "upper", "regularization", "own")

    def __init__(self, ports, context, *, lower: float, upper: float,
                 regularization: float, own: np.ndarray):
        self._ports, self._context = ports, context
        self.lower, self.upper = lower, upper
        self.regularization, self.own = regularization, own

    @property
    def xdot(self) -> np.ndarray:
        return self._ports.xdot(self._context)

    @property
    def d_psi_x_d(self) -> np.ndarray:
        return self._ports.d_psi_x_d(self._context)

    def omega_f(self) -> np.ndarray:
        return self._ports.omega_f(self._context)

    def terms(self):
        return self._ports.terms(self._context)

    def x_d(self) -> np.ndarray:
        return self._ports.x_d(self._context)

    def position_error(self) -> np.ndarray:
        return self._ports.position_error(self._context)


class Law:
    """An advancement law. Subclass it, give it a ``name`` and ``@register`` it.

    ``settings``: its own settings, each a key of the method's settings
    (``config.MethodSettings``, a scenario's top level), name to ``setting``.
    ``reads``: the inputs of ``Advancement`` it needs besides the twist and
    ``d_psi x_d`` (``omega_f``, ``task_terms``, ``x_d``); only those are
    connected. ``gated``: applied only while the classifier's correction is
    active. ``hindering_too``: it needs the classifier to let a push against
    the path through, whatever ``psi_dot_lower``. ``feeds_forward``: the
    reference's ``xddot_d`` includes ``d_psi x_d psi_ddot``.
    ``integrates_psi_ddot``: its ``next_psi_dot`` reads the previous psi_dot.
    """

    name: ClassVar[str]
    settings: ClassVar[dict] = {}
    reads: ClassVar[tuple[str, ...]] = ()
    gated: ClassVar[bool] = True
    hindering_too: ClassVar[bool] = False
    feeds_forward: ClassVar[bool] = True
    integrates_psi_ddot: ClassVar[bool] = False  # next_psi_dot reads the previous

    def rate(self, step: Step) -> float:
        """The law's psi_dot (or its target), clamped to ``[lower, upper]``."""
        raise NotImplementedError

    def hindering(self, step: Step) -> float:
        """The rate while a hindering push acts (two-sided advancement)."""
        return hindering_rate(step.xdot, step.d_psi_x_d, psi_dot_lower=step.lower,
                              band=step.regularization)

    def next_psi_dot(self, previous: float, rate: float, period: float,
                     own: np.ndarray) -> float:
        """psi_dot over the next period, from the previous one and ``rate``."""
        return rate


LAWS: dict[str, Law] = {}
# Called with the law to add (or None) and the one it replaces or removes
# (or None) before ``LAWS`` changes, to refuse it (InputError) or follow it:
# ``config`` installs one, so that the method's settings are the laws'.
_hook = None


def on_change(hook) -> None:
    """Installs the one ``hook(new, old)`` that follows ``LAWS``' changes."""
    global _hook
    _hook = hook


def _origin(cls: type) -> str:
    return f"{cls.__module__}.{cls.__qualname__}"


def register(cls: type[Law]) -> type[Law]:
    """Adds a law to ``LAWS`` under its ``name``; its ``settings`` become
    keys of the method's settings (a scenario's top level, ``Config``'s).

    InputError, one line, for a name another class has, or a setting that
    is already another law's or another key. Registering the same class
    again (its module reloaded) replaces it.
    """
    old = LAWS.get(cls.name)
    if old is not None and _origin(type(old)) != _origin(cls):
        raise InputError(f"law {cls.name!r} is already registered "
                         f"({_origin(type(old))})")
    for name in cls.settings:
        owner = next((other.name for other in LAWS.values()
                      if other is not old and name in other.settings), None)
        if owner is not None:
            raise InputError(f"law {cls.name!r}: its setting {name!r} is "
                             f"already a setting of law {owner!r}")
    law = cls()
    if _hook is not None:
        _hook(law, old)
    LAWS[cls.name] = law
    return cls


def unregister(name: str) -> None:
    """Removes a law from ``LAWS``, and its settings from the method's."""
    if name not in LAWS:
        raise InputError(f"law {name!r} is not registered")
    if _hook is not None:
        _hook(None, LAWS[name])
    del LAWS[name]


def law_settings() -> dict:
    """Every registered law's own settings, name to ``setting``."""
    return {name: declared for law in LAWS.values()
            for name, declared in law.settings.items()}


@register
class PaperLaw(Law):
    """Eq. update-rule, regularized: ``advancement_rate``."""

    name = "paper"

    def rate(self, step: Step) -> float:
        return advancement_rate(step.xdot, step.d_psi_x_d, psi_dot_upper=step.upper,
                                regularization=step.regularization,
                                psi_dot_lower=step.lower)


@register
class AuthorsLaw(Law):
    """The authors' Simulink law, the twist matched along ``Omega f``: ``authors_rate``.

    Under a hindering push it is its own rate clamped to ``[psi_dot_lower, 1]``.
    """

    name = "authors"
    settings = {"authors_regularization": setting(
        1e-4, unit="(m^2/s^3)^2", doc="the authors' law's regularization, "
        "see laws.authors_rate", low=0.0)}
    reads = ("omega_f",)

    def rate(self, step: Step) -> float:
        return authors_rate(step.xdot, step.d_psi_x_d, step.omega_f(),
                            psi_dot_upper=step.upper, regularization=step.own[0],
                            psi_dot_lower=step.lower)

    def hindering(self, step: Step) -> float:
        return authors_rate(step.xdot, step.d_psi_x_d, step.omega_f(),
                            psi_dot_upper=1.0, regularization=step.own[0],
                            psi_dot_lower=step.lower)


@register
class PsiDdotLaw(PaperLaw):
    """The Remark's law: psi_dot driven towards eq. update-rule's value, ``psi_ddot_rate``.

    The reference's acceleration leaves out ``d_psi x_d psi_ddot``.
    """

    name = "psi_ddot"
    settings = {"psi_ddot_time_constant": setting(
        0.05, unit="s", doc="the psi_ddot law's time constant, see "
        "laws.psi_ddot_rate", low=0.0, low_open=True)}
    feeds_forward = False
    integrates_psi_ddot = True

    def next_psi_dot(self, previous: float, rate: float, period: float,
                     own: np.ndarray) -> float:
        return previous + period * psi_ddot_rate(
            previous, rate, time_constant=own[0], period=period)


@register
class PhaseStoppingLaw(Law):
    """Phase stopping: the tracking error slows the phase, ``phase_stopping_rate``.

    Not gated (it slows whatever the push), and it needs the frame displaced
    either way, so its classifier lets a hindering push through.
    """

    name = "phase_stopping"
    settings = {"phase_stopping_gain": setting(
        1e5, unit="m^-2", doc="k of the phase_stopping law, psi_dot = 1 / (1 "
        "+ k ||x - x_d||^2); see laws.phase_stopping_rate", low=0.0)}
    reads = ("task_terms", "x_d")
    gated = False
    hindering_too = True

    def rate(self, step: Step) -> float:
        return phase_stopping_rate(step.position_error(), gain=step.own[0])
