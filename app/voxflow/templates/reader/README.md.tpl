# @TITLE@

A Voxflow module (written by `voxflow new-reader`) that reads @EXT@ volume
files. Once loaded, every part of Voxflow that opens volumes reads them:
VolumeSource, `voxflow info`, `voxflow formats`, the editor's file dialog
and Python.

    cmake -S . -B build -DCMAKE_PREFIX_PATH=<voxflow prefix>
    cmake --build build && ctest --test-dir build
    voxflow formats --plugin build/lib@SNAKE@.so
    voxflow info scan@EXT@ --plugin build/lib@SNAKE@.so

`src/@SNAKE@.cpp` reads a placeholder text format (see its header): replace
`readHeader`, `describe` and `read` with your format's, and the file the
test writes with a small file of yours whose values you know. Copy the
library into `~/.local/share/voxflow/plugins/` and `voxflow` and
`voxflow-editor` load it without `--plugin`.

Rebuild it when Voxflow's plugin ABI number changes (`voxflow --version`):
the loader refuses a module built for another one and says so.
