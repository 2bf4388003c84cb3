# Sourced by the CLI test scripts. Needs HMP, TMP; counts into `failures` and `checks`.
failures=0
checks=0

expect_exit2() {  # description, expected stderr fragment, command...
  local what=$1 fragment=$2
  shift 2
  checks=$((checks + 1))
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

expect_exit1() {  # description, expected stdout fragment, command...: a run that failed
  local what=$1 fragment=$2
  shift 2
  checks=$((checks + 1))
  "$@" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  if [[ $rc -ne 1 ]]; then
    echo "FAIL: $what: exit $rc, expected 1"; cat "$TMP/err"; failures=$((failures + 1)); return
  fi
  if ! grep -q -- "$fragment" "$TMP/out"; then
    echo "FAIL: $what: stdout lacks '$fragment'"; failures=$((failures + 1)); return
  fi
  echo "ok: $what"
}

finish() {
  echo "$((checks - failures)) passed, $failures failed"
  [[ $failures -eq 0 ]]
}
