#!/usr/bin/env python3
"""Every car turn of a SUMO network leaves its approach lane forward.

    maps_turns_forward.py NET.net.xml...

A connection's internal lane (its "via") is the path vehicles drive through the junction. None of
its segments of at least MIN_SEGMENT may head further from the approach lane's last heading than
the turn itself (approach to outgoing lane) plus SLACK: a segment that does is a loop back, which
sweeps a turning car through the lane beside it (maps/build_maps.sh, Braunschweig left-hand).
U-turns are left out. Exit 1, naming each offending connection, if any is found.
"""
import math
import sys
import xml.etree.ElementTree as ET

MIN_SEGMENT = 0.2  # m: netconvert leaves sub-decimetre stubs of any heading
SLACK = math.radians(60)


def shape(lane):
    return [tuple(map(float, p.split(","))) for p in lane.get("shape").split()]


def heading(a, b):
    return math.atan2(b[1] - a[1], b[0] - a[0])


def off(a, b):
    return abs(math.remainder(a - b, 2 * math.pi))


def loops(net_file):
    root = ET.parse(net_file).getroot()
    lanes = {lane.get("id"): lane for lane in root.iter("lane")}
    bad = []
    for c in root.iter("connection"):
        via = c.get("via")
        if via is None or c.get("dir") in ("t", "T"):
            continue
        src = lanes.get(f"{c.get('from')}_{c.get('fromLane')}")
        dst = lanes.get(f"{c.get('to')}_{c.get('toLane')}")
        if src is None or dst is None or "passenger" in (src.get("disallow") or "").split():
            continue
        if src.get("allow") is not None and "passenger" not in src.get("allow").split():
            continue
        s, d = shape(src), shape(dst)
        h_in = heading(s[-2], s[-1])
        turn = off(heading(d[0], d[1]), h_in)
        path = shape(lanes[via])
        worst = max((off(heading(a, b), h_in) for a, b in zip(path, path[1:]) if math.dist(a, b) >= MIN_SEGMENT),
                    default=0.0)
        if worst > turn + SLACK:
            bad.append(f"{net_file}: {src.get('id')} -> {dst.get('id')} (dir {c.get('dir')}, via {via}): a segment "
                       f"heads {math.degrees(worst):.0f} deg off the approach, the turn is {math.degrees(turn):.0f} deg")
    return bad


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    bad = [line for net in sys.argv[1:] for line in loops(net)]
    for line in bad:
        print(line)
    print(f"{len(bad)} looping turn(s) in {len(sys.argv) - 1} network(s)")
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
