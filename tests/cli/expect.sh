# Sourced by the CLI test scripts: `source expect.sh HMP_BINARY SOURCE_DIR` sets HMP and SRC and
# makes a scratch folder TMP, removed at exit; `source expect.sh` alone (tests/slurm) keeps the
# caller's. Counts into `failures` and `checks`.
if (($# >= 2)); then
  HMP=$1
  SRC=$2
  TMP=$(mktemp -d)
  trap 'rm -rf "$TMP"' EXIT
fi
failures=0
checks=0

# expect_exit CODE STREAM description fragment command...: the command exits with CODE and the
# named output (err: stderr, case-insensitive; out: stdout) contains the fragment.
expect_exit() {
  local code=$1 stream=$2 what=$3 fragment=$4
  shift 4
  checks=$((checks + 1))
  "$@" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  if [[ $rc -ne $code ]]; then
    echo "FAIL: $what: exit $rc, expected $code"; cat "$TMP/err"; failures=$((failures + 1)); return
  fi
  local grep_flags=-qF
  [[ $stream == err ]] && grep_flags=-qiF
  if ! grep $grep_flags -- "$fragment" "$TMP/$stream"; then
    echo "FAIL: $what: std$stream lacks '$fragment':"; cat "$TMP/$stream"
    failures=$((failures + 1)); return
  fi
  echo "ok: $what"
}

# Bad input: exit 2 and a message naming the problem on stderr.
expect_exit2() { expect_exit 2 err "$@"; }
# A run that failed (fell, diverged, no plan): exit 1, the result on stdout.
expect_exit1() { expect_exit 1 out "$@"; }

finish() {
  echo "$((checks - failures)) passed, $failures failed"
  [[ $failures -eq 0 ]]
}
