"""Execute the example notebooks of ``notebooks/`` and check how they are committed.

* Every notebook runs top to bottom without a cell error (nbclient) in a kernel started
  from **this** interpreter (``sys.executable``): the kernelspec is written to a temporary
  folder, so neither a system-wide ``python3`` kernelspec (whose ``argv`` is a bare
  ``python``, whatever that is on PATH) nor an activated environment is needed.
* The committed files carry no outputs and no execution counts, and equal what
  ``notebooks/make_notebooks.py`` writes (the notebooks are generated from it).
* Each notebook opens with a Markdown question and closes with a Markdown answer that
  follows the code cell computing the answer's numbers.

Skipped cleanly when the notebooks are not there (an installed wheel without the repository).
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
pytest.importorskip("ipykernel")

NB_DIR = Path(__file__).resolve().parent.parent / "notebooks"
NOTEBOOKS = ("circle-servo-mismatch.ipynb", "corner-tuning.ipynb",
             "utilisation-quote.ipynb", "program-prediction.ipynb")
KERNEL_NAME = "laserkit-test-python"
CELL_TIMEOUT_S = 600

pytestmark = pytest.mark.skipif(not (NB_DIR / "make_notebooks.py").exists(),
                                reason="notebooks/ not present (not run from the repository)")


@pytest.fixture(scope="module")
def kernel_dirs(tmp_path_factory: pytest.TempPathFactory) -> list[str]:
    """A kernelspec folder with one kernel: this interpreter running ipykernel."""
    root = tmp_path_factory.mktemp("kernels")
    spec = root / KERNEL_NAME
    spec.mkdir()
    (spec / "kernel.json").write_text(json.dumps({
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "laserkit tests", "language": "python"}), encoding="utf-8")
    return [str(root)]


def _kernel_env() -> dict[str, str]:
    # the kernel draws with ipykernel's inline backend, as for a user (CI exports Agg)
    env = dict(os.environ)
    env.pop("MPLBACKEND", None)
    env["PYDEVD_DISABLE_FILE_VALIDATION"] = "1"  # debugpy's frozen-modules note on stderr
    return env


def execute(nb: nbformat.NotebookNode, kernel_dirs: list[str]) -> nbformat.NotebookNode:
    """Run ``nb`` in place (cwd: notebooks/) with this interpreter's ipykernel."""
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import AsyncKernelManager

    ksm = KernelSpecManager(kernel_dirs=kernel_dirs, ensure_native_kernel=False)
    km = AsyncKernelManager(kernel_name=KERNEL_NAME, kernel_spec_manager=ksm)
    client = nbclient.NotebookClient(nb, km=km, kernel_name=KERNEL_NAME,
                                     timeout=CELL_TIMEOUT_S, allow_errors=False,
                                     resources={"metadata": {"path": str(NB_DIR)}})
    # the client does not own km, so ask it to shut the kernel down and close its channels
    client.execute(cleanup_kc=True, env=_kernel_env())
    return nb


def _load_generator():
    spec = importlib.util.spec_from_file_location("make_notebooks", NB_DIR / "make_notebooks.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_kernel_is_this_interpreter(kernel_dirs):
    nb = nbformat.v4.new_notebook()
    nb.cells.append(nbformat.v4.new_code_cell("import sys; print(sys.executable)"))
    out = execute(nb, kernel_dirs).cells[0].outputs
    assert [o.get("text", "").strip() for o in out if o.output_type == "stream"] \
        == [sys.executable]


def test_generator_lists_the_notebooks():
    assert tuple(_load_generator().NOTEBOOKS) == NOTEBOOKS


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_committed_notebook_is_generated_and_stripped(name):
    path = NB_DIR / name
    text = path.read_text(encoding="utf-8")
    gen = _load_generator()
    assert text == gen.render(gen.NOTEBOOKS[name]), \
        f"{name} differs from notebooks/make_notebooks.py: run python notebooks/make_notebooks.py"
    nb = nbformat.reads(text, as_version=4)
    nbformat.validate(nb)
    assert nb.nbformat == 4
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            assert cell.outputs == [], f"{name} cell {i}: outputs committed"
            assert cell.execution_count is None, f"{name} cell {i}: execution count committed"
    kinds = [c.cell_type for c in nb.cells]
    assert kinds[0] == "markdown" and nb.cells[0].source.startswith("# ")
    assert "**Question.**" in nb.cells[0].source
    assert kinds[-2:] == ["code", "markdown"] and "**Answer.**" in nb.cells[-1].source


@pytest.mark.slow
@pytest.mark.parametrize("name", NOTEBOOKS)
def test_notebook_runs(name, kernel_dirs):
    nb = nbformat.read(NB_DIR / name, as_version=4)
    execute(nb, kernel_dirs)  # raises CellExecutionError on any cell error
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert all(c.execution_count is not None for c in code)
    # the answer cell prints the numbers the closing Markdown cell describes
    answer = "".join(o.get("text", "") for o in code[-1].outputs if o.output_type == "stream")
    assert answer.strip(), f"{name}: the answer cell printed nothing"
    # no warnings or tracebacks on the kernel's stderr
    stderr = [o.text for c in code for o in c.outputs
              if o.output_type == "stream" and o.name == "stderr"]
    assert not stderr, f"{name}: stderr output {stderr}"
