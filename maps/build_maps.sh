#!/bin/sh
# Regenerates the SUMO networks of maps/ from their plain-XML sources.
#   maps/build_maps.sh [OUTDIR]      (default: maps/ itself)
# netconvert's "generated on <date>" header is stripped so that the output is reproducible
# and the committed .net.xml files can be checked byte for byte (CTest `maps_current`).
set -eu
SRC=$(cd "$(dirname "$0")" && pwd)
OUT=${1:-$SRC}
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
COMMON="--no-turnarounds --offset.disable-normalization --no-warnings"

build() {  # build NAME NETCONVERT-ARGS...
  name=$1; shift
  tmp="$OUT/.$name.net.xml.tmp"
  (cd "$SRC" && netconvert "$@" $COMMON --output-file "$tmp" >/dev/null)
  sed '/^<!-- generated on/,/^-->/d' "$tmp" > "$OUT/$name.net.xml"
  rm -f "$tmp"
}

# Urban street, left-hand traffic: 400 m, one lane each way, bike lanes, sidewalks, zebra at M.
build street --node-files street.nod.xml --edge-files street.edg.xml \
  --connection-files street.con.xml --lefthand
# The same street with right-hand traffic.
build street_righthand --node-files street.nod.xml --edge-files street.edg.xml \
  --connection-files street.con.xml
# A straight two-way street without bike lanes, left-hand traffic (cyclists ride in the car lane).
build village --node-files village.nod.xml --edge-files village.edg.xml --lefthand
# 3 x 3 junction grid, left-hand traffic, zebra crossings at every junction.
build grid --node-files grid.nod.xml --edge-files grid.edg.xml --crossings.guess --lefthand

# Real city networks shipped with SUMO (Debian package sumo-tools), for the city suite:
# Bologna's Acosta (bus lanes, traffic lights, measured demand in its route files) and
# Braunschweig (an OpenStreetMap import with sidewalks). The right-hand nets are SUMO's own,
# rewritten by netconvert (same edges, lanes and connections); the left-hand twins are their
# mirror images (east and west swapped, maps/mirror_plain.py), rebuilt from plain XML with
# --lefthand and without the original connections and traffic-light programs, so that netconvert
# lays out lanes, turns and signals for left-hand traffic. Unmirrored, every edge kept the shape
# it had for right-hand traffic while its lanes moved to the other side of it: divided roads'
# carriageways overlapped, turns looped back across the lane beside them, crossing paths ran over
# stop lines (CTest `maps_geometry` checks the junctions where that caused collisions).
ACOSTA=$SUMO_HOME/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml
BS=$SUMO_HOME/tools/game/bs3d/bs.net.xml
REAL="--offset.disable-normalization --no-warnings --ignore-errors.edge-type"
real() {  # real NAME SOURCE-NET FIX-EDGES|- [--lefthand] [NETCONVERT-ARGS...]
  name=$1; src=$2; fix=""
  [ "$3" != - ] && fix="--edge-files $SRC/$3"
  shift 3
  tmp="$OUT/.$name.net.xml.tmp"
  if [ "${1:-}" = --lefthand ]; then
    shift
    plain="$OUT/.$name.plain"
    netconvert --sumo-net-file "$src" $fix $REAL --plain-output-prefix "$plain" >/dev/null
    python3 "$SRC/mirror_plain.py" "$plain.nod.xml" "$plain.edg.xml"
    types=""
    [ -f "$plain.typ.xml" ] && types="--type-files $plain.typ.xml"
    netconvert --node-files "$plain.nod.xml" --edge-files "$plain.edg.xml" $types \
      --lefthand $REAL "$@" --output-file "$tmp" >/dev/null
    rm -f "$plain".*.xml
  else
    netconvert --sumo-net-file "$src" $fix $REAL "$@" --output-file "$tmp" >/dev/null
  fi
  sed '/^<!-- generated on/,/^-->/d' "$tmp" > "$OUT/$name.net.xml"
  rm -f "$tmp"
}
# FIX-EDGES: attribute changes to the source's edges (acosta_fix.edg.xml says why).
real acosta "$ACOSTA" acosta_fix.edg.xml
real acosta_lefthand "$ACOSTA" acosta_fix.edg.xml --lefthand
# Braunschweig's import has sidewalks on 120 of its 452 edges; on 174 others pedestrians may
# walk on the car lanes, where SUMO's pedestrians keep to the lane edge and ignore cars. Those get
# a guessed sidewalk (and the car lanes lose the pedestrian permission), junctions with
# sidewalks guessed crossings and walking areas.
BS_WALK="--sidewalks.guess.from-permissions --crossings.guess"
real braunschweig "$BS" - $BS_WALK
real braunschweig_lefthand "$BS" - --lefthand $BS_WALK
