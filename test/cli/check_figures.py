#!/usr/bin/env python3
"""Checks figures as a reader sees them: each PNG exists, decodes, has the
expected size in pixels and is not blank, and the named colours are drawn.

Usage: check_figures.py PNG --size WxH [--colour NAME=#rrggbb:MIN_PIXELS ...] [PNG --size ...]

A colour counts the pixels within 40 of it in each channel (anti-aliased
lines are drawn in shades of their colour; a 1.2-pt line of matplotlib at
100-110 dpi has a core of about 2 pixels, so a path of a few metres on a
map gives some hundreds). Blank: fewer than 3 distinct colours, or fewer
than 2 % of the pixels other than the background. Exit 1 on any failure,
each reported with the file and what is wrong.
"""
import sys

from PIL import Image


def parse(argv):
    figs, cur = [], None
    it = iter(argv)
    for a in it:
        if a == "--size":
            w, h = next(it).lower().split("x")
            cur["size"] = (int(w), int(h))
        elif a == "--colour":
            name, _, spec = next(it).partition("=")
            rgb, _, n = spec.partition(":")
            rgb = rgb.lstrip("#")
            cur["colours"].append((name, tuple(int(rgb[i:i + 2], 16) for i in (0, 2, 4)), int(n)))
        else:
            cur = {"file": a, "size": None, "colours": []}
            figs.append(cur)
    return figs


def check(fig):
    errors = []
    try:
        img = Image.open(fig["file"])
        img.load()
    except (OSError, ValueError) as e:
        return ["%s: does not decode as an image: %s" % (fig["file"], e)]
    if img.format != "PNG":
        errors.append("%s: is %s, not PNG" % (fig["file"], img.format))
    if fig["size"] and img.size != fig["size"]:
        errors.append("%s: %dx%d pixels, expected %dx%d" % ((fig["file"],) + img.size + fig["size"]))
    rgb = img.convert("RGB")
    counts = rgb.getcolors(maxcolors=1 << 24)
    total = img.size[0] * img.size[1]
    background = max(counts)[1]
    drawn = total - max(counts)[0]
    if len(counts) < 3 or drawn < 0.02 * total:
        errors.append("%s: blank (%d colours, %.1f %% drawn over the background %s)" %
                      (fig["file"], len(counts), 100.0 * drawn / total, background))
    for name, want, minimum in fig["colours"]:
        n = sum(c for c, px in counts if all(abs(px[i] - want[i]) <= 40 for i in range(3)))
        status = "ok  " if n >= minimum else "FAIL"
        print("%s %s: %s #%02x%02x%02x: %d pixels (min %d)" % ((status, fig["file"], name) + want + (n, minimum)))
        if n < minimum:
            errors.append("%s: %s (#%02x%02x%02x) has %d pixels, expected at least %d" %
                          ((fig["file"], name) + want + (n, minimum)))
    if not errors:
        print("ok   %s: %dx%d PNG, %d colours" % ((fig["file"],) + img.size + (len(counts),)))
    return errors


def main():
    figs = parse(sys.argv[1:])
    if not figs:
        print(__doc__, file=sys.stderr)
        return 2
    errors = [e for f in figs for e in check(f)]
    for e in errors:
        print("FAIL " + e, file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
