"""The analysts' notebooks under examples/ execute from top to bottom (nbclient on an ipykernel),
in the folder Jupyter would run them from; a cell that raises fails the test with its traceback."""

from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat", reason="nbformat is not installed (pip install -e '.[docs]')")
nbclient = pytest.importorskip("nbclient", reason="nbclient is not installed (pip install -e '.[docs]')")

ROOT = Path(__file__).resolve().parents[2]
NOTEBOOKS = sorted((ROOT / "examples").glob("*.ipynb"))


def test_there_are_notebooks():
    assert {p.name for p in NOTEBOOKS} >= {"pitches-as-dataframes.ipynb", "statcast-day.ipynb"}


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path, monkeypatch):
    monkeypatch.setenv("PYTHONPATH", str(ROOT))  # the kernel imports this checkout's ballthrow
    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    nb = nbformat.read(path, as_version=4)
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(path.parent)}})
    client.execute()
    codes = [c for c in nb.cells if c.cell_type == "code"]
    assert all(c.execution_count for c in codes)  # every cell ran
    assert not [o for c in codes for o in c.outputs if o.output_type == "error"]
    if path.name == "pitches-as-dataframes.ipynb":  # show()'s video came back as HTML
        assert "<video" in "".join(o.get("data", {}).get("text/html", "") for o in codes[-1].outputs)
