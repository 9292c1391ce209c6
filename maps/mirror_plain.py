#!/usr/bin/env python3
"""Mirrors a plain-XML network (netconvert --plain-output) east-west, in place.

    mirror_plain.py PREFIX.nod.xml PREFIX.edg.xml

Every x coordinate (node positions, node and edge shapes) becomes xmin + xmax - x, with xmin and
xmax the network's conversion boundary (the nodes file's <location>), which is then dropped: the
mirrored coordinates are no projection of the original geo-coordinates any more.

Why (maps/build_maps.sh): a right-hand network mirrored and built with --lefthand is a left-hand
network with the same junction geometry. Built with --lefthand unmirrored, every edge keeps the
shape it had for right-hand traffic while its lanes move to the other side of it: the two one-way
carriageways of a divided road then overlap, and approach lanes end where the junction's turns
were drawn for the other traffic side (turns looping back across the lane beside them, crossing
paths over stop lines).
"""
import re
import sys


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    nod, edg = sys.argv[1], sys.argv[2]
    with open(nod) as f:
        nodes = f.read()
    m = re.search(r'<location [^>]*convBoundary="([^"]+)"[^>]*/>', nodes)
    if m is None:
        sys.exit(f"{nod}: no <location convBoundary=...> to mirror about")
    xmin, _, xmax, _ = (float(v) for v in m.group(1).split(","))

    def x(v):
        return f"{xmin + xmax - float(v):.2f}"

    def shape(s):
        return " ".join(",".join([x(p.split(",")[0])] + p.split(",")[1:]) for p in s.split())

    for path in (nod, edg):
        with open(path) as f:
            text = f.read()
        text = re.sub(r'<location [^>]*/>\s*', "", text)
        text = re.sub(r'(\s)x="([^"]+)"', lambda g: f'{g.group(1)}x="{x(g.group(2))}"', text)
        text = re.sub(r'(\s)shape="([^"]*)"', lambda g: f'{g.group(1)}shape="{shape(g.group(2))}"', text)
        with open(path, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
