# `voxflow processors` prints JSON of every processor; --plugin adds the example's.
source "$(dirname "$0")/lib.sh"
expect 0 "processors" -- "$VOXFLOW" processors
python3 - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
procs = json.load(open(sys.argv[1]))
types = {p["type"] for p in procs}
assert "Canvas" in types, types
assert "ImageInvert" not in types
for p in procs:
    for key in ("type", "category", "description", "inports", "outports", "properties"):
        assert key in p, (p["type"], key)
    for port in p["inports"] + p["outports"]:
        assert port["name"] and port["data_type"], port
    for prop in p["properties"]:
        assert {"id", "type", "default"} <= prop.keys(), prop
print("ok: processors JSON has every field")
PY
expect 0 "processors --plugin" -- "$VOXFLOW" processors --plugin "$PLUGIN"
python3 - "$TMP/out" <<'PY' || failures=$((failures + 1))
import json, sys
procs = {p["type"]: p for p in json.load(open(sys.argv[1]))}
inv = procs["ImageInvert"]
assert inv["origin"] == "example", inv
assert inv["inports"] == [{"name": "image", "data_type": "Image", "description": "The image to invert"}], inv
assert inv["properties"][0]["id"] == "amount" and inv["properties"][0]["default"] == 1.0
print("ok: the plugin's processor is listed with its ports and properties")
PY
expect 0 "plugin from VOXFLOW_PLUGIN_PATH" -- env VOXFLOW_PLUGIN_PATH="$PLUGIN" "$VOXFLOW" processors
contains "$TMP/out" '"ImageInvert"' "VOXFLOW_PLUGIN_PATH loads the plugin"
finish
