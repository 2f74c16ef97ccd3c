# `voxflow formats` lists the volume readers as JSON.
source "$(dirname "$0")/lib.sh"
expect 0 "formats" -- "$VOXFLOW" formats
python3 - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
j = json.load(open(sys.argv[1]))
names = [f["name"] for f in j]
for want in ("nifti", "dicom", "nrrd", "raw"):
    assert want in names, names
for f in j:
    assert set(f) == {"name", "module", "extensions", "folders", "reads"}, f
    assert f["reads"] and all(e.startswith(".") and e == e.lower() for e in f["extensions"]), f
assert [f["name"] for f in j if f["folders"]] == ["dicom"], j
print("ok: formats lists every reader with extensions and a description")
PY
expect 2 "formats takes no arguments" -- "$VOXFLOW" formats extra
expect 0 "formats --help" -- "$VOXFLOW" formats --help
finish
