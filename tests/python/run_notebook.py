"""Executes a notebook headless (nbclient, the python3 kernel) and fails on
the first cell that raises; the executed copy is not written back."""
import sys

import nbclient
import nbformat

path = sys.argv[1]
notebook = nbformat.read(path, as_version=4)
nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3").execute()
images = sum(1 for cell in notebook.cells if cell.cell_type == "code"
             for out in cell.get("outputs", []) if "image/png" in out.get("data", {}))
print(f"{path}: {len(notebook.cells)} cells ran, {images} images shown")
if images == 0:
    sys.exit(f"{path}: no cell showed an image (Image._repr_png_)")
