#!/usr/bin/env bash
# Why VTK's X window aborted under xvfb-run: the same probes (bench/xvfb_reset.py) inside
# xvfb-run -a as the suite used it, inside xvfb-run with -noreset, and inside the suite's own
# Testing/run_with_xvfb.py. Writes bench/results/xvfb_reset.md (docs/HEADLESS.md quotes it).
#   bench/xvfb_reset.sh [repeats]      (default 5)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
repeats=${1:-5}
probe="$here/bench/xvfb_reset.py"
out="$here/bench/results/xvfb_reset.md"
py=/usr/bin/python3
declare -A servers=(
  [a]="xvfb-run -a -s '-screen 0 1280x1024x24'"
  [b]="xvfb-run -a -s '-noreset -screen 0 1280x1024x24'"
  [c]="$py $here/Testing/run_with_xvfb.py --"
)
declare -A names=(
  [a]="\`xvfb-run -a\` (the suite until now)"
  [b]="\`xvfb-run -a -s -noreset\`"
  [c]="\`Testing/run_with_xvfb.py\` (-noreset, -displayfd)"
)
{
  echo "# Xvfb resets: XOpenDisplay failures and VTK aborts"
  echo
  echo "Written by \`bench/xvfb_reset.sh $repeats\` on $(hostname), $(nproc) cores, $(date -u '+%Y-%m-%d %H:%M UTC'),"
  echo "load average $(cut -d" " -f1-3 /proc/loadavg), Xvfb $(dpkg-query -W -f='${Version}' xvfb 2>/dev/null). Each cell: $repeats processes, each in a server of its own."
  echo
  echo "| server | libX11: XOpenDisplay() failures in 300 back-to-back connections, per process | VTK: 20 render windows in a row, processes aborted (windows made before the abort) |"
  echo "|---|---|---|"
  for k in a b c; do
    xfail=()
    aborted=0; made=()
    for ((i = 0; i < repeats; i++)); do
      line=$(eval "${servers[$k]}" "$py" "$probe" xopen 300 2>/dev/null | grep '^xopen' || echo "xopen 300 error")
      xfail+=("$(echo "$line" | awk '{print $3}')")
      log=$(eval "${servers[$k]}" "$py" "$probe" vtk 20 2>&1 || true)
      if ! grep -q '^vtk 20 0' <<<"$log"; then
        aborted=$((aborted + 1))
        made+=("$(grep -c '^window' <<<"$log")")
      fi
    done
    echo "| ${names[$k]} | $(IFS=,; echo "${xfail[*]}" | sed 's/,/, /g') | $aborted of $repeats${made:+ ($(IFS=,; echo "${made[*]}" | sed 's/,/, /g'))} |"
  done
} > "$out.tmp"
mv "$out.tmp" "$out"
cat "$out"
