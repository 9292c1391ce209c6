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
# rewritten by netconvert (same edges, lanes and connections); the left-hand twins are rebuilt
# from their plain XML with --lefthand and without the original connections and traffic-light
# programs, so that netconvert lays out lanes, turns and signals for left-hand traffic.
ACOSTA=$SUMO_HOME/tools/sumolib/scenario/scenarios/RealWorld/acosta/acosta_buslanes.net.xml
BS=$SUMO_HOME/tools/game/bs3d/bs.net.xml
REAL="--offset.disable-normalization --no-warnings --ignore-errors.edge-type"
real() {  # real NAME SOURCE-NET [--lefthand [--node-patch FILE]] [NETCONVERT-ARGS...]
  name=$1; src=$2; shift 2
  tmp="$OUT/.$name.net.xml.tmp"
  if [ "${1:-}" = --lefthand ]; then
    shift
    patch=""
    if [ "${1:-}" = --node-patch ]; then patch=",$SRC/$2"; shift 2; fi
    plain="$OUT/.$name.plain"
    netconvert --sumo-net-file "$src" $REAL --plain-output-prefix "$plain" >/dev/null
    types=""
    [ -f "$plain.typ.xml" ] && types="--type-files $plain.typ.xml"
    netconvert --node-files "$plain.nod.xml$patch" --edge-files "$plain.edg.xml" $types \
      --lefthand $REAL "$@" --output-file "$tmp" >/dev/null
    rm -f "$plain".*.xml
  else
    netconvert --sumo-net-file "$src" $REAL "$@" --output-file "$tmp" >/dev/null
  fi
  sed '/^<!-- generated on/,/^-->/d' "$tmp" > "$OUT/$name.net.xml"
  rm -f "$tmp"
}
real acosta "$ACOSTA"
real acosta_lefthand "$ACOSTA" --lefthand
# Braunschweig's import has sidewalks on 120 of its 452 edges; on 174 others pedestrians may
# walk on the car lanes, where SUMO's pedestrians keep to the lane edge and ignore cars. Those get
# a guessed sidewalk (and the car lanes lose the pedestrian permission), junctions with
# sidewalks guessed crossings and walking areas.
BS_WALK="--sidewalks.guess.from-permissions --crossings.guess"
real braunschweig "$BS" $BS_WALK
# The left-hand rebuild keeps the edges' shapes, which end at the right-hand junctions' borders.
# At one cluster of four traffic-light nodes that left the junction too small for the mirrored
# lanes: its three right turns from the off-side lane looped back across the kerb lane (the
# internal lanes left their approach up to 176 degrees off it), and cars turning there swept
# through the ego beside them. A 15 m corner radius for that node (instead of 4 m) cuts the
# approaches back so that every turn leaves forward (CTest `maps_turns_forward`).
real braunschweig_lefthand "$BS" --lefthand --node-patch braunschweig_lefthand.patch.nod.xml $BS_WALK
