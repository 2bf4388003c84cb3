#!/usr/bin/env bash
# Bad input to the CLI: a message on stderr naming the problem, exit code 2, no crash.
set -u
HMP=$1
SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0

expect_exit2() {  # description, expected stderr fragment, command...
  local what=$1 fragment=$2
  shift 2
  "$@" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  if [[ $rc -ne 2 ]]; then
    echo "FAIL: $what: exit $rc, expected 2"; cat "$TMP/err"; failures=$((failures + 1)); return
  fi
  if ! grep -qi -- "$fragment" "$TMP/err"; then
    echo "FAIL: $what: stderr lacks '$fragment':"; cat "$TMP/err"; failures=$((failures + 1)); return
  fi
  echo "ok: $what"
}

printf '<mujoco><worldbody><geom type="box" size="1 1"</worldbody></mujoco>' >"$TMP/malformed.xml"
printf 'not: [valid' >"$TMP/bad.yaml"

expect_exit2 "info missing file" "not found" "$HMP" info "$TMP/missing.xml"
expect_exit2 "info malformed xml" "malformed.xml" "$HMP" info "$TMP/malformed.xml"
expect_exit2 "sim missing file" "not found" "$HMP" sim "$TMP/missing.xml" --duration 0.1
expect_exit2 "sim malformed xml" "cannot load" "$HMP" sim "$TMP/malformed.xml" --duration 0.1
expect_exit2 "sim unknown keyframe" "unknown keyframe 'nope'" \
  "$HMP" sim "$SRC/worlds/flat.xml" --keyframe nope --duration 0.1
expect_exit2 "sim negative duration" "duration" "$HMP" sim "$SRC/worlds/flat.xml" --duration -1
expect_exit2 "sim bad controller yaml" "bad.yaml" \
  "$HMP" sim "$SRC/worlds/flat.xml" --duration 0.1 --controller-config "$TMP/bad.yaml"
expect_exit2 "render unknown camera" "no camera named" \
  "$HMP" render "$SRC/worlds/flat.xml" --out "$TMP/x.png" --camera nosuchcam
expect_exit2 "unknown subcommand" "" "$HMP" frobnicate
expect_exit2 "render without --out" "out" "$HMP" render "$SRC/worlds/flat.xml"

echo "$((10 - failures)) passed, $failures failed"
[[ $failures -eq 0 ]]
