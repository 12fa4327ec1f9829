"""The examples of the README and of docs/importers.md run as written (from
the repository's root, on the FMUs and the CLI the test command built), so a
page cannot show code that no longer works; where a line ends in a comment
`# -> TEXT`, the run must print TEXT (the README's figure of the closed loop
is this run's). The Python package's example is run by python/tests against
the installed wheel."""
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", ROOT / "docs" / "importers.md"]
CLI = "target/release/rocket-guidance"


def blocks(lang):
    for page in PAGES:
        for i, m in enumerate(re.finditer(rf"^```{lang}\n(.*?)^```", page.read_text(), re.S | re.M)):
            yield page, i, m.group(1)


def python_blocks():
    return [pytest.param(code, id=f"{page.relative_to(ROOT)}-{i}")
            for page, i, code in blocks("python") if "import rocket_guidance" not in code]


def cli_blocks():
    """The shell blocks that only run the CLI."""
    return [pytest.param(code, id=f"{page.relative_to(ROOT)}-{i}") for page, i, code in blocks("sh")
            if all(line.startswith(CLI) for line in code.splitlines() if line.strip())]


def expected(code):
    return [m.group(1).strip() for m in re.finditer(r"#\s*->\s*(.+)$", code, re.M)]


@pytest.mark.parametrize("code", python_blocks())
def test_the_python_example_runs_and_prints_what_it_says(code):
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    for text in expected(code):
        assert text in r.stdout, (text, r.stdout)


@pytest.mark.parametrize("code", cli_blocks())
def test_the_cli_example_runs(code, tmp_path):
    """Run in a scratch folder (its outputs land there), the CLI reached
    through a link to target/."""
    os.symlink(ROOT / "target", tmp_path / "target")
    for line in code.splitlines():
        command = line.split("#")[0].split()
        if command:
            r = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, timeout=600)
            assert r.returncode == 0, (line, r.stderr[-3000:])


def test_the_pages_have_examples():
    assert len(python_blocks()) >= 4 and len(cli_blocks()) >= 1
    assert any(expected(p.values[0]) for p in python_blocks())
    assert expected("x = 1  # -> 2.0e-05 m") == ["2.0e-05 m"]


def test_the_link_checker_finds_broken_links_and_anchors(tmp_path, monkeypatch):
    sys.path.insert(0, str(ROOT / "scripts"))
    import check_links
    monkeypatch.setattr(check_links, "ROOT", tmp_path)
    (tmp_path / "b.md").write_text("# The `beta_hold`: a title\n\n## Again\n\n## Again\n")
    page = tmp_path / "a.md"
    page.write_text("[ok](b.md#the-beta_hold-a-title) [ok2](b.md#again-1) [self](#top) [web](https://x.org)\n"
                    "# Top\n`[in code](nowhere.md)`\n```\n[fenced](nowhere.md)\n```\n"
                    "[gone](c.md) [bad anchor](b.md#nothing)\n")
    broken, external, count = check_links.check([page])
    assert external == {"https://x.org"} and count == 6, (broken, count)
    assert broken == ["a.md:7: c.md: no such file", "a.md:7: b.md#nothing: no heading #nothing in b.md"], broken
