# Class 4: inputs that used to hang or grow without bound. A FIFO or a device
# given as a workspace is refused at once (only regular files are read), a
# huge workspace file is refused before it is read, and a 50,000-processor
# chain loads in seconds whatever the order of its connections (the cycle
# check is one O(V+E) pass, not a search per connection) and renders.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

mkfifo "$TMP/fifo.json"
refused 1 100 10 "validate a FIFO" -- "$VOXFLOW" validate "$TMP/fifo.json"
contains "$TMP/err" "fifo.json: cannot open the workspace file: not a regular file (a FIFO)" "says it is a FIFO"
refused 1 100 10 "render a FIFO" -- "$VOXFLOW" render "$TMP/fifo.json" --out "$TMP/out"
contains "$TMP/err" "not a regular file (a FIFO)" "render says so too"

refused 1 100 10 "validate /dev/zero" -- "$VOXFLOW" validate /dev/zero
contains "$TMP/err" "/dev/zero: cannot open the workspace file: not a regular file (a character device)" "says it is a device"

truncate -s 300G "$TMP/huge.json"
refused 1 100 10 "validate a sparse 300 GB workspace" -- "$VOXFLOW" validate "$TMP/huge.json"
contains "$TMP/err" "too large: 307200 MiB, the limit is 64 MiB" "names the size and the limit"

# NumberSource-free chains of real processors: Background -> EdgeDetect x N -> Canvas.
python3 - "$TMP" 50000 <<'PY'
import random, sys
tmp, n = sys.argv[1], int(sys.argv[2])
procs = ['{"id": "bg", "type": "Background"}', '{"id": "canvas", "type": "Canvas"}']
procs += ['{"id": "e%d", "type": "EdgeDetect"}' % i for i in range(n)]
links = [["bg.image", "e0.image"]] + [["e%d.image" % (i - 1), "e%d.image" % i] for i in range(1, n)]
links.append(["e%d.image" % (n - 1), "canvas.image"])
def write(name, order, extra=()):
    conns = ", ".join('["%s", "%s"]' % tuple(links[i]) for i in order)
    for c in extra:
        conns += ', ["%s", "%s"]' % c
    open(f"{tmp}/{name}", "w").write('{"format": "voxflow-workspace", "version": 1, "processors": [%s], '
                                      '"connections": [%s]}' % (", ".join(procs), conns))
order = list(range(len(links)))
write("forward.json", order)
write("backward.json", order[::-1])
random.seed(14)
random.shuffle(order)
write("shuffled.json", order)
# Closing the loop into the background's free (optional) inport.
write("cycle.json", list(range(len(links)))[::-1], [("e%d.image" % (n - 1), "bg.image")])
PY
for order in forward backward shuffled; do
  refused 0 1500 60 "validate a 50,000-processor chain, connections listed $order" -- "$VOXFLOW" validate "$TMP/$order.json"
  contains "$TMP/out" "(50002 processors, 50001 connections, 0 links)" "all of it is built"
done
# And it renders: the evaluation order is found without recursion (no stack
# to exhaust), and nothing re-walks the chain per processor.
refused 0 1500 60 "render a 50,000-processor chain (4 x 4 pixels)" -- "$VOXFLOW" render "$TMP/shuffled.json" --out "$TMP/chain" --size 4x4
contains "$TMP/out" "canvas.png" "the canvas is written"
refused 1 1500 60 "validate a 50,000-processor chain with a connection that closes a cycle" -- "$VOXFLOW" validate "$TMP/cycle.json"
contains "$TMP/err" "cycle.json:/connections/50001: cannot connect e49999.image (Image) to bg.image (Image): it would close a cycle" "names the connection"
finish
