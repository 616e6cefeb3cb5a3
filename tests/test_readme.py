"""The README and the docs: commands that run as written, links that resolve, no stray references."""

import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from trajadv_drake.apps.cli import parser

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def commands() -> list[str]:
    """Every command in the README: the lines of its bash blocks, then inline code that runs one."""
    blocks = re.findall(r"```bash\n(.*?)```", README, flags=re.S)
    lines = [line.split("  #")[0].strip() for block in blocks
             for line in block.splitlines() if line.strip()]
    prose = re.sub(r"```.*?```", "", README, flags=re.S)
    inline = re.findall(r"`((?:\.venv/bin/\w|python|pip|trajadv )[^`]*)`", prose)
    return lines + inline


def test_the_first_two_commands_install_reproduce_and_test():
    first, second = commands()[:2]
    assert first.startswith("python3 -m venv .venv && .venv/bin/pip install -e")
    assert first.endswith(".venv/bin/trajadv reproduce --out results")
    assert second == ".venv/bin/python -m pytest -q"


def test_every_later_command_runs_from_the_venv_as_written():
    later = commands()[2:]
    assert len(later) >= 8
    scripts = {}
    for command in later:
        program, *args = shlex.split(command)
        # Nothing activates .venv, so a bare `trajadv` or `python` would fail.
        assert program in (".venv/bin/trajadv", ".venv/bin/python"), command
        if program == ".venv/bin/trajadv":
            if args == ["--version"]:
                continue
            parser().parse_args(args)  # exits (fails the test) on a bad command
        else:
            script, *options = args
            assert (ROOT / script).is_file(), command
            scripts.setdefault(script, set()).update(
                o for o in options if o.startswith("--"))
    assert scripts
    for script, options in scripts.items():
        done = subprocess.run([sys.executable, str(ROOT / script), "--help"],
                              capture_output=True, text=True, timeout=120)
        assert done.returncode == 0, done.stderr
        for option in options:
            assert option in done.stdout, (script, option)


def test_graphviz_is_named_with_its_install_line_and_the_dot_fallback():
    assert "`sudo apt-get install graphviz`" in README
    assert "writes only `closed_loop.dot`" in README


@pytest.mark.parametrize("word", ["issue", "tracker", "session", "ticket"])
def test_no_words_about_how_the_project_is_managed(word):
    assert not re.search(rf"\b{word}", README, flags=re.I), word


def test_every_link_and_image_resolves():
    targets = re.findall(r"\]\(([^)#]+)\)", README)
    targets += re.findall(r"`((?:docs|diagrams|scenarios|benchmarks|models|tests)/[^`*]+)`",
                          README)
    assert "docs/design.md" in targets and "docs/scenario.md" in targets
    for target in targets:
        if "://" not in target:
            assert (ROOT / target.split()[0]).exists(), target


def tracked_text_files():
    listed = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True,
                            text=True, check=True).stdout.split()
    for name in listed:
        path = ROOT / name
        if path.suffix in (".py", ".md", ".toml", ".yaml", ".dot", ".txt", ".urdf"):
            yield name, path.read_text()


def test_nothing_refers_outside_the_repository_for_its_design():
    outside = ["../" + "shared", "/work/" + "shared", "DESIGN" + ".md"]
    for name, text in tracked_text_files():
        for needle in outside:
            assert needle not in text, (name, needle)


def test_design_references_name_the_design_document():
    mentions = [(name, m) for name, text in tracked_text_files()
                for m in re.findall(r"[\w./-]*design\.md", text, flags=re.I)]
    assert len(mentions) >= 8
    assert {m for _, m in mentions} == {"docs/design.md"}, mentions
    assert (ROOT / "docs/design.md").is_file()
