"""The closed loop of docs/design.md as pictures: ``diagrams/<name>.{dot,svg,png}``.

Three pictures, one per Diagram of the closed loop (``PICTURES``):
``closed_loop`` (the station, the method and the logger, with the signals
between them), ``station`` (the robot, the human, the F/T sensor) and
``method`` (``trajectory_advancement``: the paper's blocks). Each is drawn
from the Diagram itself: a node per subsystem, named after it, with its type
and only its connected ports (the plant's dozens of unused ports stay out),
the Diagram's own input and output ports at its left and right, and one
edge per connection. The DOT text depends only on the names, so it is the
same on every run. SVG and PNG are drawn with pydot, which calls
Graphviz's ``dot`` program.
"""

from __future__ import annotations

import html
import sys
from collections.abc import Callable
from pathlib import Path

import pydot
from pydrake.systems.framework import Diagram

from ..common.output import staged_dir
from ..runs.closed_loop import ClosedLoop, build_closed_loop
from ..runs.scenario import Scenario

PICTURES: dict[str, Callable[[ClosedLoop], Diagram]] = {
    "closed_loop": lambda loop: loop.diagram,
    "station": lambda loop: loop.station.diagram,
    "method": lambda loop: loop.method.diagram,
}
INSTALL_DOT = ("install Graphviz to render SVG and PNG: `sudo apt-get install graphviz` "
               "(macOS: `brew install graphviz`)")
INPUTS, OUTPUTS = "inputs", "outputs"  # the nodes of a Diagram's own ports
# Graphviz's layout: left to right, as the paper's block diagram reads; the
# ranks close together so that a picture is not a long strip.
GRAPH = ('rankdir=LR; ranksep=0.3; nodesep=0.4; newrank=true;\n'
         'node [shape=plaintext, fontname="Helvetica", fontsize=11];\n'
         'edge [fontname="Helvetica", fontsize=9, arrowsize=0.6];\n')


def connections(diagram: Diagram) -> list[tuple[str, str, str, str]]:
    """Every signal of ``diagram`` as (source, output, target, input) names.

    The Diagram's own input ports are the sources of ``INPUTS``, its output
    ports the targets of ``OUTPUTS``.
    """
    found = []
    for (target, i), (source, j) in diagram.connection_map().items():
        found.append((source.get_name(), source.get_output_port(j).get_name(),
                      target.get_name(), target.get_input_port(i).get_name()))
    for k in range(diagram.num_input_ports()):
        port = diagram.get_input_port(k)
        for target, i in diagram.GetInputPortLocators(port.get_index()):
            found.append((INPUTS, port.get_name(), target.get_name(),
                          target.get_input_port(i).get_name()))
    for k in range(diagram.num_output_ports()):
        port = diagram.get_output_port(k)
        source, j = diagram.get_output_port_locator(port.get_index())
        found.append((source.get_name(), source.get_output_port(j).get_name(),
                      OUTPUTS, port.get_name()))
    return sorted(found)


def _node(name: str, kind: str, inputs: list[str], outputs: list[str]) -> str:
    """A system as an HTML-like table: its name and type, then its ports."""
    rows = [f'<TR><TD COLSPAN="2" BGCOLOR="lightgrey"><B>{html.escape(name)}</B>'
            + (f'<BR/><FONT POINT-SIZE="9">{html.escape(kind)}</FONT>' if kind else "")
            + "</TD></TR>"]
    for k in range(max(len(inputs), len(outputs))):
        cells = []
        for side, ports in (("u", inputs), ("y", outputs)):
            align = "LEFT" if side == "u" else "RIGHT"
            if k < len(ports):
                cells.append(f'<TD PORT="{side}_{ports[k]}" ALIGN="{align}">'
                             f"{html.escape(ports[k])}</TD>")
            else:
                cells.append("<TD></TD>")
        rows.append("<TR>" + "".join(cells) + "</TR>")
    return (f'"{name}" [label=<<TABLE BORDER="1" CELLBORDER="0" CELLSPACING="0" '
            f'CELLPADDING="2">{"".join(rows)}</TABLE>>];\n')


def graphviz_text(diagram: Diagram, name: str) -> str:
    """The DOT text of ``diagram``'s picture (see the module docstring)."""
    edges = connections(diagram)
    used_in: dict[str, list[str]] = {}
    used_out: dict[str, list[str]] = {}
    for source, output, target, input_ in edges:
        used_out.setdefault(source, [])
        if output not in used_out[source]:
            used_out[source].append(output)
        used_in.setdefault(target, [])
        if input_ not in used_in[target]:
            used_in[target].append(input_)
    lines = [f'digraph {name} {{\n', GRAPH,
             f'label=<<B>{html.escape(diagram.get_name())}</B>>; labelloc=t;\n']
    if diagram.num_input_ports():
        lines.append("{rank=source; " + _node(
            INPUTS, "", [], [diagram.get_input_port(k).get_name()
                             for k in range(diagram.num_input_ports())]) + "}\n")
    for system in diagram.GetSystems():
        system_name = system.get_name()
        kind = type(system).__name__.split("_[")[0]
        ins = [system.get_input_port(k).get_name() for k in range(system.num_input_ports())]
        outs = [system.get_output_port(k).get_name()
                for k in range(system.num_output_ports())]
        lines.append(_node(system_name, kind,
                           [p for p in ins if p in used_in.get(system_name, [])],
                           [p for p in outs if p in used_out.get(system_name, [])]))
    if diagram.num_output_ports():
        lines.append("{rank=sink; " + _node(
            OUTPUTS, "", [diagram.get_output_port(k).get_name()
                          for k in range(diagram.num_output_ports())], []) + "}\n")
    for source, output, target, input_ in edges:
        lines.append(f'"{source}":"y_{output}":e -> "{target}":"u_{input_}":w;\n')
    lines.append("}\n")
    return "".join(lines)


def render_diagram(out_dir: Path, scenario=None) -> list[Path]:
    """Writes each picture of ``PICTURES`` as ``.dot``, ``.svg`` and ``.png``.

    ``scenario`` defaults to ``Scenario()``. Where Graphviz's ``dot`` is
    missing, only the DOT files are written and one line on stderr says how
    to get it. The files are written into a temporary folder beside
    ``out_dir`` and moved into place when complete. Returns the files written.
    """
    loop = build_closed_loop(scenario if scenario is not None else Scenario())
    out_dir = Path(out_dir)
    names = []
    with staged_dir(out_dir) as tmp:
        graphs = {}
        for stem, diagram_of in PICTURES.items():
            dot = graphviz_text(diagram_of(loop), stem)
            (tmp / f"{stem}.dot").write_text(dot)
            names.append(f"{stem}.dot")
            graphs[stem] = pydot.graph_from_dot_data(dot)[0]
        try:
            for stem, graph in graphs.items():
                for fmt in ("svg", "png"):
                    graph.write(str(tmp / f"{stem}.{fmt}"), format=fmt)
                    names.append(f"{stem}.{fmt}")
        except FileNotFoundError:  # pydot's OSError(ENOENT): no `dot` on PATH
            print(f"trajadv diagram: Graphviz's `dot` was not found, wrote only "
                  f"the .dot files in {out_dir}; {INSTALL_DOT}", file=sys.stderr)
            names = [n for n in names if n.endswith(".dot")]
            for partial in tmp.iterdir():
                if partial.name not in names:
                    partial.unlink()
    return [out_dir / name for name in names]
