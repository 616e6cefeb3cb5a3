"""Fixtures shared by several test modules."""

import io

import pytest

from trajadv_drake.studies.comparison import compare


@pytest.fixture(scope="session")
def compare_study(tmp_path_factory):
    """``trajadv compare``'s folder and rows, as the command makes them.

    Its 32 runs are the suite's longest study: test_compare and test_docs
    share this one.
    """
    out = tmp_path_factory.mktemp("compare") / "out"
    rows = compare(out, progress=io.StringIO())
    return out, rows
