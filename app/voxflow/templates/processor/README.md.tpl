# @TITLE@

A Voxflow plugin with one processor, `@NAME@` (written by
`voxflow new-processor`, kind `@KIND@`). See `src/@SNAKE@.h` for its ports
and properties.

## Build and test

Against an installed Voxflow (`cmake --install` or the Debian package):

    cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/voxflow/prefix
    cmake --build build
    ctest --test-dir build --output-on-failure

The test loads the built plugin as `voxflow` does and runs the processor on
the golf-ball phantom through a network.

## Use

    voxflow processors --plugin build/lib@SNAKE@.so      # lists @NAME@
    voxflow render my-workspace.json --plugin build/lib@SNAKE@.so

or copy `build/lib@SNAKE@.so` into `~/.local/share/voxflow/plugins/` and
`voxflow` and `voxflow-editor` load it without `--plugin` (`voxflow plugins`
shows what was found).

Rebuild it when Voxflow's plugin ABI number changes (`voxflow --version`):
the loader refuses a plugin built for another one and says so.
