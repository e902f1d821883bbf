#!/usr/bin/env python3
"""Writes image-morph.png: the picture the image-morph example dissolves and reforms.

A 96 x 64 RGBA emblem on a transparent background: a disc whose hue sweeps around its centre, with
two eyes and a smile cut out (so the reformed image is recognisably the same, and upright). Pure
standard library (zlib PNG writer), so it runs anywhere: python3 generate_image_morph.py
"""
import colorsys
import math
import struct
import zlib

W, H = 96, 64


def pixel(x, y):
    cx, cy, r = W / 2, H / 2, 29.0
    dx, dy = x + 0.5 - cx, y + 0.5 - cy
    d = math.hypot(dx, dy)
    if d > r:
        return (0, 0, 0, 0)
    for ex in (-10.0, 10.0):
        if math.hypot(dx - ex, dy + 8.0) < 4.5:
            return (0, 0, 0, 0)
    # The smile: a band of the circle of radius 15 around the centre, lower half only.
    if dy > 2.0 and 11.0 < d < 16.0 and abs(dx) < 13.0:
        return (0, 0, 0, 0)
    hue = (math.atan2(dy, dx) / (2 * math.pi)) % 1.0
    rr, gg, bb = colorsys.hsv_to_rgb(hue, 0.75, 1.0 - 0.35 * d / r)
    return (int(rr * 255), int(gg * 255), int(bb * 255), 255)


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def main():
    raw = b"".join(b"\x00" + bytes(c for x in range(W) for c in pixel(x, y)) for y in range(H))
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", W, H, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open("image-morph.png", "wb") as f:
        f.write(png)
    inside = sum(1 for y in range(H) for x in range(W) if pixel(x, y)[3])
    print(f"image-morph.png: {W}x{H}, {inside} opaque pixels")


if __name__ == "__main__":
    main()
