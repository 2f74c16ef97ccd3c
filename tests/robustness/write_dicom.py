"""Small DICOM files for the hostile-input cases, written byte by byte
(explicit VR little endian, Part 10 preamble and meta header), so that each
case says exactly which attribute is wrong. No DICOM library needed.

    write(path, rows, cols, pixels, **attributes)

attributes (all optional): series, instance, position (x, y, z), orientation
(6 numbers), spacing (row, col), bits_stored, signed, frames (the Number of
Frames text, e.g. "0"), slope, intercept, modality, sop_class,
grid_offsets (list), bits_allocated (16 or 32)."""
import struct

CT = "1.2.840.10008.5.1.4.1.1.2"
RT_DOSE = "1.2.840.10008.5.1.4.1.1.481.2"


def _element(group, elem, vr, value):
    if isinstance(value, str):
        data = value.encode("ascii")
        if len(data) % 2:
            data += b"\0" if vr == "UI" else b" "
    else:
        data = value
    tag = struct.pack("<HH", group, elem)
    if vr in ("OB", "OW", "OF", "SQ", "UT", "UN"):
        return tag + vr.encode() + b"\0\0" + struct.pack("<I", len(data)) + data
    return tag + vr.encode() + struct.pack("<H", len(data)) + data


def _ds(values):
    return "\\".join(repr(float(v)) if not isinstance(v, str) else v for v in values)


def write(path, rows, cols, pixels, series="1.2.3.4", instance=1, position=(0, 0, 0),
          orientation=(1, 0, 0, 0, 1, 0), spacing=(1, 1), bits_stored=None, signed=False, frames=None,
          slope=None, intercept=None, modality="CT", sop_class=CT, grid_offsets=None, bits_allocated=16):
    uid = f"{series}.{instance}"
    meta = b"".join([
        _element(0x0002, 0x0001, "OB", b"\0\1"),
        _element(0x0002, 0x0002, "UI", sop_class),
        _element(0x0002, 0x0003, "UI", uid),
        _element(0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1"),
    ])
    meta = _element(0x0002, 0x0000, "UL", struct.pack("<I", len(meta))) + meta
    us = lambda v: struct.pack("<H", v)
    fmt = {16: ("<H", "<h"), 32: ("<I", "<i")}[bits_allocated][1 if signed else 0]
    items = [
        (0x0008, 0x0016, "UI", sop_class), (0x0008, 0x0018, "UI", uid), (0x0008, 0x0060, "CS", modality),
        (0x0020, 0x000D, "UI", "1.2.3"), (0x0020, 0x000E, "UI", series), (0x0020, 0x0013, "IS", str(instance)),
        (0x0020, 0x0032, "DS", _ds(position)), (0x0020, 0x0037, "DS", _ds(orientation)),
        (0x0028, 0x0002, "US", us(1)), (0x0028, 0x0004, "CS", "MONOCHROME2"),
    ]
    if frames is not None:
        items.append((0x0028, 0x0008, "IS", str(frames)))
    stored = bits_stored if bits_stored is not None else bits_allocated
    items += [
        (0x0028, 0x0010, "US", us(rows)), (0x0028, 0x0011, "US", us(cols)),
        (0x0028, 0x0030, "DS", _ds(spacing)), (0x0028, 0x0100, "US", us(bits_allocated)),
        (0x0028, 0x0101, "US", us(stored)), (0x0028, 0x0102, "US", us(stored - 1)),
        (0x0028, 0x0103, "US", us(1 if signed else 0)),
    ]
    if intercept is not None:
        items.append((0x0028, 0x1052, "DS", str(intercept)))
    if slope is not None:
        items.append((0x0028, 0x1053, "DS", str(slope)))
    if grid_offsets is not None:
        items.append((0x3004, 0x000C, "DS", _ds(grid_offsets)))
    data = b"".join(struct.pack(fmt, v) for v in pixels)
    items.append((0x7FE0, 0x0010, "OW", data))
    body = b"".join(_element(*i) for i in items)
    with open(path, "wb") as f:
        f.write(b"\0" * 128 + b"DICM" + meta + body)
