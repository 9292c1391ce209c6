#!/usr/bin/env python3
"""Junction geometry checks of SUMO networks (the repairs of maps/build_maps.sh).

    maps_geometry.py [--turns-forward NET...] [--stop-lines-clear NET JUNCTION]... [--opposing-apart NET...]

--turns-forward: every car turn of NET leaves its approach lane forward. A connection's internal
lane (its "via") is the path vehicles drive through the junction; none of its segments of at
least MIN_SEGMENT may head further from the approach lane's last heading than the turn itself
(approach to outgoing lane) plus SLACK. A segment that does is a loop back, which sweeps a turning
car through the lane beside it. U-turns are left out.

--stop-lines-clear: at JUNCTION of NET, the path of every car connection stays STOP_LINE_CLEAR
away from the stop line (the end point) of every other normal approach lane for cars: a car
waiting there at a red light is not driven into by crossing traffic.

--opposing-apart: no two normal lanes open to cars run against each other (headings more than
90 deg apart) with centre lines closer than OPPOSING_APART over OPPOSING_RUN or more: two cars
meeting there would touch. (SUMO's Acosta draws edge m2, 78 -> 43, on top of lane 124_0 the other
way; maps/build_maps.sh opens m2 to buses only.)

Exit 1, naming each offending connection or lane pair, if any check fails.
"""
import argparse
import math
import xml.etree.ElementTree as ET

MIN_SEGMENT = 0.2  # m: netconvert leaves sub-decimetre stubs of any heading
SLACK = math.radians(60)
STOP_LINE_CLEAR = 1.0  # m, between path centre line and stop-line centre
OPPOSING_APART = 2.0  # m between centre lines: two 1.8 m wide cars side by side just clear
OPPOSING_RUN = 1.0  # m of a lane's length
STEP = 0.5  # m, sampling of a lane's centre line


def shape(lane):
    return [tuple(map(float, p.split(","))) for p in lane.get("shape").split()]


def heading(a, b):
    return math.atan2(b[1] - a[1], b[0] - a[0])


def off(a, b):
    return abs(math.remainder(a - b, 2 * math.pi))


def allows_cars(lane):
    if lane.get("allow") is not None:
        return "passenger" in lane.get("allow").split()
    return "passenger" not in (lane.get("disallow") or "").split()


def car_connections(root, lanes):
    """(connection, approach lane, outgoing lane) of every car connection with an internal lane."""
    for c in root.iter("connection"):
        src = lanes.get(f"{c.get('from')}_{c.get('fromLane')}")
        dst = lanes.get(f"{c.get('to')}_{c.get('toLane')}")
        if c.get("via") is not None and src is not None and dst is not None and allows_cars(src):
            yield c, src, dst


def loops(net_file, root, lanes):
    bad = []
    for c, src, dst in car_connections(root, lanes):
        if c.get("dir") in ("t", "T"):
            continue
        via = c.get("via")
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


def point_to_segment(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    n = dx * dx + dy * dy
    t = 0.0 if n == 0.0 else min(1.0, max(0.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / n))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def stop_lines(net_file, root, lanes, junction):
    edges = {e.get("id"): e for e in root.iter("edge") if e.get("function") is None}
    here = [(c, src) for c, src, _ in car_connections(root, lanes)
            if c.get("from") in edges and edges[c.get("from")].get("to") == junction]
    if not here:
        return [f"{net_file}: junction {junction} has no car connections"]
    approaches = {src.get("id"): src for _, src in here}
    bad = []
    for lane_id, lane in approaches.items():
        stop = shape(lane)[-1]
        for c, src in here:
            if c.get("from") == lane_id.rsplit("_", 1)[0]:  # the same approach
                continue
            path = shape(lanes[c.get("via")])
            d = min(point_to_segment(stop, a, b) for a, b in zip(path, path[1:]))
            if d < STOP_LINE_CLEAR:
                bad.append(f"{net_file}: junction {junction}: {src.get('id')} -> {c.get('to')}_{c.get('toLane')} "
                           f"(via {c.get('via')}) passes {d:.2f} m from the stop line of {lane_id}")
    return bad


def samples(pts):
    """(point, heading) every STEP along a polyline."""
    for a, b in zip(pts, pts[1:]):
        n = max(1, int(math.dist(a, b) / STEP))
        h = heading(a, b)
        for i in range(n):
            yield (a[0] + (b[0] - a[0]) * i / n, a[1] + (b[1] - a[1]) * i / n), h


def opposing(net_file, root, lanes):
    cell = 2.0 * OPPOSING_APART
    segments, grid = [], {}
    for e in root.iter("edge"):
        if e.get("function") is not None:
            continue
        for lane in e.iter("lane"):
            if not allows_cars(lane):
                continue
            pts = shape(lane)
            for a, b in zip(pts, pts[1:]):
                i = len(segments)
                segments.append((e.get("id"), lane.get("id"), a, b, heading(a, b)))
                for p, _ in samples([a, b]):
                    grid.setdefault((int(p[0] // cell), int(p[1] // cell)), set()).add(i)
                grid.setdefault((int(b[0] // cell), int(b[1] // cell)), set()).add(i)
    run = {}
    for edge, lane_id, a, b, _ in segments:
        for p, h in samples([a, b]):
            cx, cy = int(p[0] // cell), int(p[1] // cell)
            near = set()
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    near |= grid.get((cx + dx, cy + dy), set())
            hit = {segments[j][1] for j in near if segments[j][0] != edge and off(segments[j][4], h) > math.pi / 2
                   and point_to_segment(p, segments[j][2], segments[j][3]) < OPPOSING_APART}
            for other in hit:
                run[(lane_id, other)] = run.get((lane_id, other), 0.0) + STEP
    return [f"{net_file}: lanes {a} and {b} run against each other closer than {OPPOSING_APART} m for {d:.1f} m"
            for (a, b), d in sorted(run.items()) if d >= OPPOSING_RUN and a < b]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--turns-forward", nargs="+", default=[], metavar="NET")
    parser.add_argument("--stop-lines-clear", nargs=2, action="append", default=[], metavar=("NET", "JUNCTION"))
    parser.add_argument("--opposing-apart", nargs="+", default=[], metavar="NET")
    args = parser.parse_args()
    parsed = {}

    def load(net_file):
        if net_file not in parsed:
            root = ET.parse(net_file).getroot()
            parsed[net_file] = (root, {lane.get("id"): lane for lane in root.iter("lane")})
        return parsed[net_file]

    bad = [line for net in args.turns_forward for line in loops(net, *load(net))]
    bad += [line for net, junction in args.stop_lines_clear for line in stop_lines(net, *load(net), junction)]
    bad += [line for net in args.opposing_apart for line in opposing(net, *load(net))]
    for line in bad:
        print(line)
    print(f"{len(bad)} problem(s): turns forward in {len(args.turns_forward)} network(s), stop lines clear at "
          f"{len(args.stop_lines_clear)} junction(s), opposing lanes apart in {len(args.opposing_apart)} network(s)")
    raise SystemExit(1 if bad else 0)


if __name__ == "__main__":
    main()
