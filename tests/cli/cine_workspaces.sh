# The cardiac cine workspaces (real data, scripts/fetch-data.sh) render
# legible stills with nothing tuned: the automatic opacity covers a part of
# the picture (the blood pools), not all of it and not nothing; the edge
# still has cold and warm edges; the difference still has red and green.
source "$(dirname "$0")/lib.sh"
export PYTHONPATH="$(dirname "$0")${PYTHONPATH:+:$PYTHONPATH}"
if [ ! -f "$SRC/data-cache/cine/MR-MONO2-8-16x-heart.dcm" ]; then
  echo "SKIP: $SRC/data-cache/cine/MR-MONO2-8-16x-heart.dcm is missing (run scripts/fetch-data.sh)"
  finish
  exit 0
fi
expect 0 "render cine-heart-edges.json" -- "$VOXFLOW" render "$SRC/workspaces/cine-heart-edges.json" \
  --out "$TMP/edges" --set legend.enabled=false
expect 0 "render cine-heart-difference.json" -- "$VOXFLOW" render "$SRC/workspaces/cine-heart-difference.json" \
  --out "$TMP/difference" --set legend.enabled=false
python3 - "$TMP/edges/canvas.png" "$TMP/difference/canvas.png" <<'PY' || failures=$((failures + 1))
import sys
from png_pixels import read_png
def kinds(path):
    grey = cold = warm = red = green = 0
    rows = read_png(path)
    for row in rows:
        for r, g, b, a in row:
            if max(r, g, b) < 16:
                continue
            if abs(r - g) < 12 and abs(g - b) < 12:
                grey += 1
            elif b > r + 40:
                cold += 1
            elif r > b + 40 and g > 60:
                warm += 1  # yellow to orange
            elif r > g + 60 and r > b + 60:
                red += 1
            elif g > r + 60 and g > b + 60:
                green += 1
    return len(rows) * len(rows[0]), grey, cold, warm, red, green
n, grey, cold, warm, red, green = kinds(sys.argv[1])
assert 0.03 < grey / n < 0.4, f"edges: the rendered step covers {100 * grey / n:.1f} % of the picture"
assert cold > 1000 and warm + red > 1000, f"edges: {cold} cold and {warm + red} warm edge pixels"
print(f"ok: cine edges: step t covers {100 * grey / n:.1f} %, {cold} cold and {warm + red} warm edge pixels")
n, grey, cold, warm, red, green = kinds(sys.argv[2])
assert 0.03 < grey / n < 0.4, f"difference: both steps cover {100 * grey / n:.1f} % of the picture"
assert red > 300 and green > 300, f"difference: {red} red and {green} green pixels"
print(f"ok: cine difference: both steps cover {100 * grey / n:.1f} %, {red} red (t only) and {green} green (t+1 only)")
PY
finish
