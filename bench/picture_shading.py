#!/usr/bin/python3
"""How much a singplot picture's shading varies: the number of pixels of one colour family and
the standard deviation of their luminance (issue 36: a flat-shaded surface is about 5 of 255).

    bench/picture_shading.py PNG [--color '#cc2222'] [--min-saturation 0.3] [--hue-degrees 20]

A pixel belongs to the family when its hue is within --hue-degrees of the colour's and its
saturation is at least --min-saturation: the white background, the grey cube lines, black
text and their anti-aliased edges are all unsaturated, so they drop out, while the colour
darkened or lightened by shading keeps its hue. Run with Debian's /usr/bin/python3 (PIL).
"""
import argparse
import colorsys
import sys

from PIL import Image


def parse_color(text):
    text = text.lstrip("#")
    if len(text) != 6:
        raise argparse.ArgumentTypeError(f"expected #rrggbb, got '{text}'")
    return tuple(int(text[i:i + 2], 16) / 255 for i in (0, 2, 4))


def hue_distance(a, b):
    d = abs(a - b) % 1.0
    return min(d, 1.0 - d)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("png")
    parser.add_argument("--color", type=parse_color, default=parse_color("#cc2222"))
    parser.add_argument("--min-saturation", type=float, default=0.3)
    parser.add_argument("--hue-degrees", type=float, default=20.0)
    args = parser.parse_args()

    target_hue, target_saturation, _ = colorsys.rgb_to_hsv(*args.color)
    if target_saturation < args.min_saturation:
        sys.exit("error: the colour is not saturated enough to tell its pixels from grey")
    tolerance = args.hue_degrees / 360
    pixels = Image.open(args.png).convert("RGB").getdata()
    # Counted once per distinct colour: pictures have few, and colorsys is slow per pixel.
    histogram = {}
    for rgb in pixels:
        histogram[rgb] = histogram.get(rgb, 0) + 1
    count, total, total_squares = 0, 0.0, 0.0
    for (r, g, b), n in histogram.items():
        hue, saturation, _ = colorsys.rgb_to_hsv(r / 255, g / 255, b / 255)
        if saturation < args.min_saturation or hue_distance(hue, target_hue) > tolerance:
            continue
        luminance = 0.2126 * r + 0.7152 * g + 0.0722 * b
        count += n
        total += n * luminance
        total_squares += n * luminance * luminance
    if count == 0:
        sys.exit("error: no pixel of that colour")
    mean = total / count
    std = max(total_squares / count - mean * mean, 0.0) ** 0.5
    print(f"pixels {count} luminance mean {mean:.1f} std {std:.1f}")


if __name__ == "__main__":
    main()
