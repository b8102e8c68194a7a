#!/usr/bin/env bash
# Regenerates the "Measured (30 s, ...)" table of docs/control.md: the hand-set trot (problems/params/hand.yaml,
# osc-closed) at each speed, then the baselines (osc-open with hand_baselines.yaml, hip-torque with hand_hip.yaml),
# each a 30 s `gaittune simulate`, printed as the doc's Markdown rows.
# Usage: bash scripts/control_table.sh [--bin BUILD/gaittune]
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
bin="$src/build/gaittune"
while [ $# -gt 0 ]; do
  case "$1" in
    --bin) bin="$2"; shift 2 ;;
    *) echo "control_table: unknown option $1 (usage: [--bin BUILD/gaittune])" >&2; exit 2 ;;
  esac
done
[ -x "$bin" ] || { echo "control_table: $bin: not built" >&2; exit 2; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

# run PARAMS CONTROLLER SPEED: one 30 s trot; its summary.json in $tmp/<controller>-<speed>/
run() {
  "$bin" simulate --params "$src/problems/params/$1" --controller "$2" --speed "$3" --duration 30 --no-plots \
    --out "$tmp/$2-$3" >/dev/null 2>&1
}
# get CONTROLLER SPEED KEY: one top-level value of the run's summary.json (written one key per line)
get() {
  sed -n "s/^  \"$3\": \"\{0,1\}\([^\",]*\)\"\{0,1\},\{0,1\}\$/\1/p" "$tmp/$1-$2/summary.json"
}

echo "| V (m/s) | mean v_x | stance roll / pitch err RMS (deg) | steps | slips |"
echo "|---|---|---|---|---|"
for v in 1.5 3.6 4.0 4.5; do
  run hand.yaml osc-closed "$v"
  if [ "$(get osc-closed "$v" fell)" = true ]; then
    printf '| %s | fell (%s) at %.3g s | | | |\n' "$v" "$(get osc-closed "$v" fall_reason)" "$(get osc-closed "$v" survived_s)"
  else
    printf '| %s | %.3f | %.3f / %.3f | %d | %.0f %% |\n' "$v" "$(get osc-closed "$v" mean_speed_x)" \
      "$(get osc-closed "$v" stance_roll_err_rms_deg)" "$(get osc-closed "$v" stance_pitch_err_rms_deg)" \
      "$(get osc-closed "$v" steps)" "$(awk "BEGIN {print 100 * $(get osc-closed "$v" friction_slip_fraction)}")"
  fi
done
line="Baselines:"
for c in osc-open hip-torque; do
  params=hand_baselines.yaml
  [ "$c" = hip-torque ] && params=hand_hip.yaml
  line+=" $c ($params)"
  for v in 1.5 2.5 3.6; do
    run "$params" "$c" "$v"
    if [ "$(get "$c" "$v" fell)" = true ]; then
      line+=" $v fell at $(printf '%.2g' "$(get "$c" "$v" survived_s)") s,"
    else
      line+=" $v → $(printf '%.3f' "$(get "$c" "$v" mean_speed_x)") (30 s),"
    fi
  done
  line="${line%,};"
done
echo "${line%;}."
