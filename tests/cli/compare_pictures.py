"""compare_pictures.py REFERENCE.png PICTURE.png: exit 0 when both have the
same size and no channel of any pixel differs by more than 1 (of 255);
prints how many pixels differ at all and the largest difference."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_pixels import read_png  # noqa: E402


def main(reference, picture):
    if not os.path.exists(picture):
        print(f"  {picture} was not written")
        return 1
    a, b = read_png(reference), read_png(picture)
    if len(a) != len(b) or len(a[0]) != len(b[0]):
        print(f"  size {len(b[0])}x{len(b)}, expected {len(a[0])}x{len(a)}")
        return 1
    differing, largest = 0, 0
    for row_a, row_b in zip(a, b):
        for pa, pb in zip(row_a, row_b):
            d = max(abs(x - y) for x, y in zip(pa, pb))
            if d:
                differing += 1
                largest = max(largest, d)
    print(f"  {differing} of {len(a) * len(a[0])} pixels differ, by at most {largest}")
    return 0 if largest <= 1 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
