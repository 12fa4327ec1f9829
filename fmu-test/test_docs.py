"""The Python examples of the README and of docs/importers.md run as
written (from the repository's root, on the FMUs the test command built),
so a page cannot show code that no longer works. The Python package's
example is run by python/tests against the installed wheel."""
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", ROOT / "docs" / "importers.md"]


def blocks():
    for page in PAGES:
        for i, m in enumerate(re.finditer(r"^```python\n(.*?)^```", page.read_text(), re.S | re.M)):
            code = m.group(1)
            if "import rocket_guidance" not in code:
                yield pytest.param(code, id=f"{page.relative_to(ROOT)}-{i}")


@pytest.mark.parametrize("code", list(blocks()))
def test_the_example_runs(code):
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]


def test_the_pages_have_examples():
    assert len(list(blocks())) >= 3
