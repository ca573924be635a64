"""examples/design_exploration.ipynb runs from top to bottom with Debian's nbclient and the
module on the path, draws its figure and compares its two designs; and the committed copy
keeps its outputs (the figure a reader sees without running it), with no error or stderr in
them."""
import copy
import os
import pathlib
import re

import nbclient
import nbformat

NOTEBOOK = pathlib.Path(__file__).resolve().parents[2] / "examples" / "design_exploration.ipynb"


def outputs(nb, kind):
    return [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
            if o.get("output_type") == kind or kind in o.get("data", {})]


def test_the_committed_notebook_keeps_its_figure_and_no_errors():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    assert outputs(nb, "image/png"), "the committed notebook has no figure: run it and save"
    assert not outputs(nb, "error")
    assert not [o for o in outputs(nb, "stream") if o["name"] == "stderr"]


def test_the_notebook_runs_and_compares_two_designs(tmp_path):
    nb = copy.deepcopy(nbformat.read(NOTEBOOK, as_version=4))
    for c in nb.cells:
        c.pop("outputs", None) if c.cell_type == "code" else None
    # The kernel inherits PYTHONPATH (the module); its debugger's notice about frozen modules
    # is noise on stderr.
    os.environ["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"
    client = nbclient.NotebookClient(nb, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()  # raises CellExecutionError on any failing cell
    assert len(outputs(nb, "image/png")) == 1
    text = "".join(o["text"] for o in outputs(nb, "stream") if o["name"] == "stdout")
    assert "paper_dead_weights" in text
    # The summary table's four designs, then the comparison with its standard error.
    for m in ("0.05", "0.10", "0.20", "0.40"):
        assert re.search(rf"^{m}\s+-?\d", text, re.M), text
    found = re.search(r"mean error 0\.4 kg - 0\.05 kg: ([+-]\d+\.\d+) % \+- (\d+\.\d+) %", text)
    assert found, text
    assert float(found.group(2)) > 0.0
    assert ("not distinguishable" in text) == (abs(float(found.group(1))) <= 2 * float(found.group(2)))
