#!/usr/bin/env bash
# memcheck over a real pipeline of a few hundred frames through both elements:
# no invalid access, no uninitialised value used, no definite leak. The frames
# are rendered beforehand (the renderer is not what is checked) and read back
# raw, so valgrind's time goes to turbinenav and mavlinksink.
#   test_memcheck.sh OUT_DIR SUPPRESSIONS
set -euo pipefail
out=$1 supp=$2
mkdir -p "$out"
frames=300
gst-launch-1.0 -q turbinesrc path=approach num-buffers=$frames \
  ! video/x-raw,format=I420,width=480,height=270,framerate=30/1 ! filesink location="$out/clip.i420"

status=0
GST_REGISTRY_FORK=no valgrind --leak-check=full --errors-for-leak-kinds=definite \
  --show-leak-kinds=definite --track-origins=yes --error-exitcode=3 --num-callers=30 \
  --suppressions=/usr/share/glib-2.0/valgrind/glib.supp --suppressions="$supp" \
  gst-launch-1.0 -q filesrc location="$out/clip.i420" \
  ! rawvideoparse width=480 height=270 format=i420 framerate=30/1 \
  ! turbinenav overlay=true telemetry-location="$out/telemetry.jsonl" ! tee name=t \
  t. ! queue ! mavlinksink device=udp://127.0.0.1:14599 \
  t. ! queue ! fakesink >"$out/memcheck.log" 2>&1 || status=$?
grep -E "ERROR SUMMARY|definitely lost" "$out/memcheck.log" || true
if [ "$status" -ne 0 ]; then
  echo "memcheck: errors (status $status), see $out/memcheck.log"
  grep -E -A12 "Invalid|uninitialised|definitely lost in" "$out/memcheck.log" | head -80
  exit 1
fi
# The frames went through recognition, not around it.
lines=$(wc -l <"$out/telemetry.jsonl")
detected=$(grep -c '"detected": true' "$out/telemetry.jsonl" || true)
echo "memcheck: $lines frames through turbinenav and mavlinksink, hub detected on $detected, no errors"
[ "$lines" -eq "$frames" ] && [ "$detected" -ge $((frames / 2)) ]
