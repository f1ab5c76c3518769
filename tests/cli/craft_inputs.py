#!/usr/bin/env python3
"""Writes the small files that would cost a careless reader a lot: images
whose headers promise far more than their bytes hold. Standard library only.

  craft_inputs.py gif-canvas PATH [INDEX]
                                     an 8000 x 8000 GIF of 100 one-pixel
                                     frames of colour INDEX (0 black, 1 white)
  craft_inputs.py png-header PATH    a PNG whose header says 16384 x 16384
"""
import struct
import sys
import zlib


def gif_canvas(path, index="0"):
    # Logical screen 8000 x 8000 with a 2-colour global table; 100 images of
    # one pixel each. A reader that keeps every frame as RGBA on the whole
    # canvas would need 100 x 256 MB.
    out = bytearray(b"GIF89a")
    out += struct.pack("<HHBBB", 8000, 8000, 0x80, 0, 0)
    out += bytes([0, 0, 0, 255, 255, 255])
    for _ in range(100):
        out += bytes([0x21, 0xF9, 4, 0, 10, 0, 0, 0])  # 0.1 s a frame
        out += b"\x2c" + struct.pack("<HHHHB", 0, 0, 1, 1, 0)
        # LZW in 3-bit codes: clear (4), the index, end (5).
        code = 4 | int(index) << 3 | 5 << 6
        out += bytes([2, 2, code & 0xFF, code >> 8, 0])
    out += b"\x3b"
    with open(path, "wb") as f:
        f.write(out)


def png_chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(
        ">I", zlib.crc32(body) & 0xFFFFFFFF)


def png_header(path):
    # 16384 x 16384 RGBA promised (a gigabyte decoded); one row given.
    data = b"\x89PNG\r\n\x1a\n"
    data += png_chunk(b"IHDR", struct.pack(">IIBBBBB", 16384, 16384, 8, 6, 0,
                                           0, 0))
    data += png_chunk(b"IDAT", zlib.compress(b"\0" * (1 + 4 * 16384)))
    data += png_chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(data)


if __name__ == "__main__":
    {"gif-canvas": gif_canvas, "png-header": png_header}[sys.argv[1]](
        *sys.argv[2:])
