"""examples/closed_loop.ipynb, committed with its outputs, executed again with
the installed package: every cell runs, and each code cell prints what the
committed notebook shows (the numbers are the package's, the dispersion's
random numbers seeded), and draws its figures."""
import nbclient
import nbformat

from conftest import ROOT

NOTEBOOK = ROOT / "examples" / "closed_loop.ipynb"


def printed(cell):
    return "".join(o.get("text", "") for o in cell.get("outputs", []) if o.output_type == "stream"
                   and o.name == "stdout")


def figures(cell):
    return sum("image/png" in o.get("data", {}) for o in cell.get("outputs", []))


def test_the_notebook_runs_and_shows_what_it_was_committed_with(tmp_path):
    committed = nbformat.read(NOTEBOOK, as_version=4)
    nb = nbformat.read(NOTEBOOK, as_version=4)
    for c in nb.cells:
        if c.cell_type == "code":
            c.outputs = []
    nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    code = [(a, b) for a, b in zip(committed.cells, nb.cells) if a.cell_type == "code"]
    assert len(code) == 5
    for old, new in code:
        assert printed(new) == printed(old), new.source[:60]
        assert figures(new) == figures(old), new.source[:60]
    assert sum(figures(c) for _, c in code) == 2
    assert "loop on: max |deviation| 0.5" in "".join(printed(c) for _, c in code)
