"""What the figures' legends say: colour is a run, line style a quantity, one force drawn once.

Short runs (2.5 s, pushes at t = 1 s for 0.75 s) drawn by the builders of
``trajadv reproduce``, ``trajadv run --plot`` and ``trajadv compare``.
"""

import dataclasses
import io
import re

import pytest
from test_reproduction import legend_overlaps

from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.scenario import HumanConfig, Scenario, WrenchPulse
from trajadv_drake.runs.verdict import classify_run
from trajadv_drake.studies.comparison import VARIANTS
from trajadv_drake.studies.comparison_figures import (
    LABELS,
    SHORT,
    coinciding,
    compare_figure,
    lyapunov_figure,
)
from trajadv_drake.studies.figures import advancement_figure, plt, run_figure

DURATION = 2.5
PUSH = dict(start=1.0, duration=0.75)
# "(a)": how Table I's runs a to f are named; a panel letter would read so.
RUN_LETTER = re.compile(r"\([a-f]\)")
PSI_EQUALS_T = r"reference with $\psi = t$"


def scenario(wrench=None, variant="paper", **changes) -> Scenario:
    law, mode = VARIANTS[variant]
    base = Scenario(duration=DURATION, law=law)
    wrenches = [] if wrench is None else [WrenchPulse(**PUSH, wrench=wrench)]
    return dataclasses.replace(
        base, wrenches=wrenches,
        controller=dataclasses.replace(base.controller, mode=mode), **changes)


@pytest.fixture(scope="module")
def runs():
    """Table I-like pushes: (a) along +x, (e) along -y; and no push."""
    return {"a": simulate(scenario([10.0, 0, 0, 0, 0, 0])),
            "e": simulate(scenario([0, -10.0, 0, 0, 0, 0])),
            "none": simulate(scenario())}


@pytest.fixture(scope="module")
def scripted(runs):
    """One scripted push under three controllers: the same force in each."""
    push = [10.0, 0, 0, 0, 0, 0]
    return {"paper": runs["a"],
            "time": simulate(scenario(push, "time")),
            "impedance": simulate(scenario(push, "impedance"))}


@pytest.fixture(scope="module")
def spring():
    """The spring human under two controllers: the force follows the robot."""
    human = HumanConfig(model="spring", start=PUSH["start"], duration=1.0)
    return {variant: simulate(scenario(variant=variant, human=human))
            for variant in ("paper", "time")}


def legend_texts(fig) -> list[list[str]]:
    return [[text.get_text() for text in legend.get_texts()]
            for legend in fig.legends]


def all_texts(fig) -> list[str]:
    """Every legend entry, legend title, panel title and the figure's title."""
    texts = [text for legend in legend_texts(fig) for text in legend]
    texts += [legend.get_title().get_text() for legend in fig.legends]
    return texts + [ax.get_title() for ax in fig.axes] + [fig.get_suptitle()]


def test_colour_names_the_run_and_line_style_the_quantity(runs):
    kinds = {name: classify_run(log) for name, log in runs.items()}
    fig = advancement_figure(runs, kinds, "three short runs")
    run_key, style_key = legend_texts(fig)
    assert run_key == [f"run {name}: {kinds[name]}" for name in runs]
    # (a) pushes along x, (e) along y, no push: the path's axis, x.
    assert style_key == ["force along x", "force along y", PSI_EQUALS_T]
    for text in run_key + style_key:
        assert not re.match(r"^\([a-f]\) f_", text), text
        assert not RUN_LETTER.search(text), text
    # The panels' titles have no letters that would read as runs a to f.
    for ax in fig.axes:
        assert not RUN_LETTER.search(ax.get_title()), ax.get_title()
    plt.close(fig)


def test_the_style_key_shows_the_styles_drawn(runs):
    kinds = {name: classify_run(log) for name, log in runs.items()}
    fig = advancement_figure(runs, kinds, "three short runs")
    wrench, _, _, psi, reference, _ = fig.axes
    _, style_key = fig.legends
    key = {text.get_text(): handle.get_linestyle() for text, handle
           in zip(style_key.get_texts(), style_key.legend_handles, strict=True)}
    drawn = {line.get_linestyle() for line in wrench.get_lines()}
    assert drawn == {key["force along x"], key["force along y"]}
    # The psi = t line, once in the psi panel and once in the reference's.
    for ax in (psi, reference):
        assert [line.get_linestyle() for line in ax.get_lines()].count(
            key[PSI_EQUALS_T]) == 1
    plt.close(fig)


def test_the_run_figure_of_one_log_has_no_table_letters(runs):
    log = runs["a"]
    fig = run_figure(log)
    run_key, style_key = legend_texts(fig)
    assert run_key == [f"this run: {classify_run(log)}"]
    assert style_key == ["force along x", PSI_EQUALS_T]
    for text in all_texts(fig):
        assert not RUN_LETTER.search(text), text
        assert not re.search(r"\brun [a-f]\b", text), text
    plt.close(fig)


def test_one_scripted_force_is_drawn_once_and_said_to_be_the_same(scripted):
    fig = compare_figure(scripted, "one scripted push")
    force = fig.axes[1]
    (line,) = force.get_lines()
    assert line.get_label() == "the human's force, the same under all 3 controllers"
    assert "the same under every controller" in force.get_title()
    (key,) = legend_texts(fig)
    assert key == [LABELS[name] for name in scripted] + [line.get_label()]
    # The other panels keep one curve per controller.
    for ax in (fig.axes[0], fig.axes[2]):
        assert [line.get_label() for line in ax.get_lines()] == \
            [LABELS[name] for name in scripted]
    plt.close(fig)


def test_forces_that_differ_are_drawn_per_controller(spring):
    fig = compare_figure(spring, "the spring human")
    force = fig.axes[1]
    assert [line.get_label() for line in force.get_lines()] == \
        [LABELS[name] for name in spring]
    assert "same" not in force.get_title()
    (key,) = legend_texts(fig)
    assert key == [LABELS[name] for name in spring]
    plt.close(fig)


def test_runs_that_coincide_are_drawn_once_named_together(runs):
    """With no push the paper's law keeps psi = t: its run is the rejecting
    controller's, sample for sample; the impedance's is not."""
    quiet = {"paper": runs["none"], "time": simulate(scenario(variant="time")),
             "impedance": simulate(scenario(variant="impedance"))}
    assert coinciding(quiet) == [["paper", "time"], ["impedance"]]
    fig = compare_figure(quiet, "no push")
    both = f"{SHORT['paper']} = {SHORT['time']}"
    for ax in (fig.axes[0], fig.axes[2]):
        assert [line.get_label() for line in ax.get_lines()] == \
            [both, LABELS["impedance"]]
    (key,) = legend_texts(fig)
    assert key[:2] == [both, LABELS["impedance"]]
    assert legend_overlaps(fig) == []
    plt.close(fig)


def test_runs_apart_by_more_than_the_tolerance_are_not_merged(scripted):
    # The same push under the paper's law and the rejecting controller: the
    # same force, psi and tracking error apart.
    assert coinciding(scripted) == [[name] for name in scripted]


def test_the_figures_cite_the_paper_s_equation_numbers(runs, scripted):
    """Not its LaTeX labels (eq. update-rule): the printed paper's (9), (11)."""
    assert "eq. (9)" in LABELS["paper"] and "eq. (9)" in SHORT["paper"]
    figures = [compare_figure(scripted, "push"), lyapunov_figure(runs["a"])]
    assert "(eq. (11))" in figures[1].axes[0].get_title()
    for fig in figures:
        for text in all_texts(fig):
            assert not re.search(r"eq\. [a-z]", text), text
        plt.close(fig)


def test_no_legend_covers_data(runs, scripted, spring):
    kinds = {name: classify_run(log) for name, log in runs.items()}
    figures = {"advancement": advancement_figure(runs, kinds, "three short runs"),
               "run": run_figure(runs["e"]),
               "compare, scripted": compare_figure(scripted, "one scripted push"),
               "compare, spring": compare_figure(spring, "the spring human")}
    for name, fig in figures.items():
        assert fig.legends, name
        assert legend_overlaps(fig) == [], name
        plt.close(fig)


def png(fig) -> bytes:
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=130)
    plt.close(fig)
    return buffer.getvalue()


def test_the_same_logs_give_the_same_png(runs, scripted):
    assert png(run_figure(runs["a"])) == png(run_figure(runs["a"]))
    assert png(compare_figure(scripted, "push")) == png(compare_figure(scripted, "push"))
