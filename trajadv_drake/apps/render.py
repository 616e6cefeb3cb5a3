"""The closed loop of docs/design.md as a picture: ``diagrams/closed_loop.{dot,svg,png}``.

``render_diagram`` builds the closed loop, asks Drake for its Graphviz text
(``GetGraphvizString``, one level deep), and makes it read like the paper's
block diagram: the logging systems (``LOGGING``) are dropped, the plant is
split into an inputs node and an outputs node (Drake's ``split`` option) so
the loop reads left to right, and Drake's node ids, which are process-wide system
counters, are replaced by the system names (``plant_in``, ``controller``, ...)
so the DOT text is the same on every run. SVG and PNG are drawn with pydot,
which calls Graphviz's ``dot`` program.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pydot
from pydrake.systems.framework import Diagram

from ..common.output import staged_dir
from ..runs.closed_loop import build_closed_loop
from ..runs.run_log import LOGGING
from ..runs.scenario import Scenario

STEM = "closed_loop"
GRAPHVIZ_OPTIONS = {"plant/split": "I/O"}
INSTALL_DOT = ("install Graphviz to render SVG and PNG: `sudo apt-get install graphviz` "
               "(macOS: `brew install graphviz`)")

# Drake's DOT, one level deep: a node block per subsystem, ``s<id>`` (or
# ``s<id>in`` / ``s<id>out`` when split), ending with a line ``>];``, and one
# edge per connection, ``s<a>:y<i>:e -> s<b>:u<j>:w``.
_NODE = re.compile(r"^(s\d+)(in|out)?( \[.*?^>\];\n)", re.S | re.M)
_EDGE = re.compile(r"^(?P<source>s\d+)(?P<out>in|out)?:y(?P<output>\d+):e -> "
                   r"(?P<target>s\d+)(?P<into>in|out)?:u(?P<input>\d+):w\n", re.M)
_GRAPH = re.compile(r"^digraph _(\d+) \{$", re.M)
_NAME_SHOWN = re.compile(r"^name=(.*)$", re.M)
_IDENTIFIER = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")


def render_diagram(out_dir: Path, scenario=None) -> list[Path]:
    """Writes ``closed_loop.dot``, ``.svg`` and ``.png`` of the closed loop.

    ``scenario`` defaults to ``Scenario()``. Where Graphviz's ``dot`` is
    missing, only the DOT is written and one line on stderr says how to get
    it. The files are written into a temporary folder beside ``out_dir`` and
    moved into place when complete. Returns the files written.
    """
    loop = build_closed_loop(scenario if scenario is not None else Scenario())
    dot = graphviz_text(loop.diagram)

    out_dir = Path(out_dir)
    with staged_dir(out_dir) as tmp:
        names = [f"{STEM}.dot"]
        (tmp / names[0]).write_text(dot)
        graph = pydot.graph_from_dot_data(dot)[0]
        try:
            for fmt in ("svg", "png"):
                graph.write(str(tmp / f"{STEM}.{fmt}"), format=fmt)
                names.append(f"{STEM}.{fmt}")
        except FileNotFoundError:  # pydot's OSError(ENOENT): no `dot` on PATH
            print(f"trajadv diagram: Graphviz's `dot` was not found, wrote only "
                  f"{out_dir / names[0]}; {INSTALL_DOT}", file=sys.stderr)
            names = names[:1]
            for partial in tmp.iterdir():
                if partial.name not in names:
                    partial.unlink()
    return [out_dir / name for name in names]


def graphviz_text(diagram: Diagram) -> str:
    """The diagram's DOT without loggers, node ids named after the systems."""
    dot = diagram.GetGraphvizString(max_depth=1, options=GRAPHVIZ_OPTIONS)
    return normalize(dot, diagram)


def node_ids(diagram: Diagram) -> dict[str, str]:
    """The DOT node id of each subsystem that ``graphviz_text`` keeps, by name.

    A split system has two nodes, ``<id>_in`` and ``<id>_out``.
    """
    ids, taken = {}, set()
    for system in diagram.GetSystems():
        if system.get_name() in LOGGING:
            continue
        name = system.get_name()
        node = name if _IDENTIFIER.fullmatch(name) else ""
        if not node or node in taken or node in ("node", "edge", "graph"):
            node = f"system{len(ids)}"
        ids[name] = node
        taken.add(node)
    return ids


def normalize(dot: str, diagram: Diagram) -> str:
    """Drops the loggers from Drake's DOT and renames its nodes and graph.

    Drake's ``s<id>`` node ids and the ``_<id>`` graph id count every system
    made so far in the process; the result names them after the systems
    instead, so it is the same on every run. Raises RuntimeError if the text
    is not laid out as Drake 1.x writes it.
    """
    blocks = list(_NODE.finditer(dot))
    drake_ids = list(dict.fromkeys(m.group(1) for m in blocks))
    systems = diagram.GetSystems()
    if len(drake_ids) != len(systems):
        raise RuntimeError(f"the diagram's DOT has {len(drake_ids)} nodes for "
                           f"{len(systems)} systems; Drake's format changed?")
    # Drake lists the nodes in the order the systems were added.
    named = node_ids(diagram)
    renamed: dict[str, str | None] = {}
    for drake_id, system in zip(drake_ids, systems):
        renamed[drake_id] = named.get(system.get_name())
        label = next(m.group(0) for m in blocks if m.group(1) == drake_id)
        shown = _NAME_SHOWN.search(label)
        if shown and shown.group(1) != system.get_name():
            raise RuntimeError(f"DOT node {drake_id} is {shown.group(1)}, "
                               f"expected {system.get_name()}")

    def node(match: re.Match) -> str:
        new = renamed[match.group(1)]
        if new is None:  # a logging system
            return ""
        side = f"_{match.group(2)}" if match.group(2) else ""
        return new + side + match.group(3)

    def edge(match: re.Match) -> tuple[tuple[int, int], str] | None:
        source, target = renamed[match["source"]], renamed[match["target"]]
        if source is None or target is None:
            return None
        out = f"_{match['out']}" if match["out"] else ""
        into = f"_{match['into']}" if match["into"] else ""
        line = (f"{source}{out}:y{match['output']}:e -> "
                f"{target}{into}:u{match['input']}:w\n")
        return (order[match["target"]], int(match["input"])), line

    # Drake writes the edges in the order of a map keyed by pointers, so
    # they are sorted here by target system and input port: one edge each.
    order = {drake_id: i for i, drake_id in enumerate(drake_ids)}
    edges = list(_EDGE.finditer(dot))
    if not edges:
        raise RuntimeError("the diagram's DOT has no edges; Drake's format changed?")
    kept = sorted(filter(None, map(edge, edges)))
    dot = (dot[:edges[0].start()] + "".join(line for _, line in kept)
           + _EDGE.sub("", dot[edges[0].start():]))
    dot = _NODE.sub(node, dot)
    graph = _GRAPH.search(dot)
    if graph is None:
        raise RuntimeError("the diagram's DOT has no `digraph _<id>` line")
    number = graph.group(1)
    dot = _GRAPH.sub("digraph closed_loop {", dot, count=1)
    return re.sub(rf"^subgraph cluster{number}(\w*) \{{$", r"subgraph cluster_\1 {",
                  dot, flags=re.M)
