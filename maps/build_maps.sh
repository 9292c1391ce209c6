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
# 3 x 3 junction grid, left-hand traffic, zebra crossings at every junction.
build grid --node-files grid.nod.xml --edge-files grid.edg.xml --crossings.guess --lefthand
