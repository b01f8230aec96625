#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# A picture of a report page's 3D replay at a time, with Debian's headless chromium:
#   scripts/replay_screenshot.sh out/scenario1/report.html replay.png 20
# (WebGL through SwiftShader, so no GPU or display is needed.)
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 REPORT.html OUT.png [TIME_S]" >&2
  exit 2
fi
page=$(realpath "$1")
out=$(realpath -m "$2")
time=${3:-0}
chromium --headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader \
  --hide-scrollbars --window-size=1280,1700 --virtual-time-budget=5000 \
  --screenshot="$out" "file://$page#t=$time" 2>/dev/null
