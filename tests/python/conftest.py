"""Shared fixtures: the repository root, the built command line, small maps written per test."""
import os
import struct
import subprocess
import zlib

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BERLIN = os.path.join(ROOT, "maps", "Berlin_1_256.map")
BERLIN_SCEN = os.path.join(ROOT, "maps", "Berlin_1_256-random-20.scen")


def taut_cli(*args):
    """Runs the built `taut` and returns the CompletedProcess."""
    return subprocess.run([os.environ["TAUT_CLI"], *args], capture_output=True, text=True)


def write_pgm(path, pixels, maxval=255):
    """A P5 image of a 2-D array of pixel values (row 0 on top)."""
    pixels = np.asarray(pixels)
    h, w = pixels.shape
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n%d\n" % (w, h, maxval))
        f.write(pixels.astype(np.uint8).tobytes())


def write_png(path, pixels):
    """A PNG of an (h, w) gray, (h, w, 2) gray+alpha, (h, w, 3) RGB or (h, w, 4) RGBA uint8 array."""
    pixels = np.asarray(pixels, dtype=np.uint8)
    if pixels.ndim == 2:
        pixels = pixels[:, :, None]
    h, w, c = pixels.shape
    colour = {1: 0, 2: 4, 3: 2, 4: 6}[c]

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    raw = b"".join(b"\x00" + pixels[y].tobytes() for y in range(h))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, colour, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


def write_ros_map(folder, pixels, mode="trinary", negate=0, origin=(-2.0, 1.5), resolution=0.1, image="m.pgm"):
    """m.yaml and its image (PGM, or PNG when `image` ends in .png)."""
    (write_png if image.endswith(".png") else write_pgm)(os.path.join(folder, image), pixels)
    path = os.path.join(folder, "m.yaml")
    with open(path, "w") as f:
        f.write("image: %s\nmode: %s\nresolution: %r\norigin: [%r, %r, 0.0]\nnegate: %d\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n" % (image, mode, resolution, origin[0], origin[1],
                                                                  negate))
    return path


@pytest.fixture
def room(tmp_path):
    """A 9 x 5 MovingAI map with a wall (column 4, rows 0-3): (path, occupied array)."""
    occ = np.zeros((5, 9), dtype=bool)
    occ[0:4, 4] = True
    path = tmp_path / "room.map"
    path.write_text("type octile\nheight 5\nwidth 9\nmap\n" +
                    "".join("".join("@" if b else "." for b in row) + "\n" for row in occ))
    return str(path), occ
