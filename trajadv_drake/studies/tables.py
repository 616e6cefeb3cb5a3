"""The studies' tables: rows (dataclasses) as CSV and as Markdown.

The CSV has one column per field, named after it, with floats to six
significant digits; the Markdown table's columns are chosen and formatted
for people (``Column``).
"""

from __future__ import annotations

import csv
import dataclasses
import io
from collections.abc import Callable, Sequence
from dataclasses import dataclass


@dataclass(frozen=True)
class Column:
    """One column of a Markdown table: its header and how a row's cell reads."""

    header: str
    cell: Callable[[object], str]


def csv_text(rows: Sequence, schema: type) -> str:
    """The rows (instances of the dataclass ``schema``) as CSV text."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(f.name for f in dataclasses.fields(schema))
    for row in rows:
        writer.writerow(f"{v:.6g}" if isinstance(v, float) else v
                        for v in dataclasses.astuple(row))
    return buffer.getvalue()


def markdown(rows: Sequence, columns: Sequence[Column]) -> str:
    """The rows as a Markdown table of ``columns``."""
    lines = ["| " + " | ".join(c.header for c in columns) + " |",
             "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(c.cell(row) for c in columns) + " |" for row in rows]
    return "\n".join(lines) + "\n"
