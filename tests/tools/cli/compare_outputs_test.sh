#!/usr/bin/env bash
# tests/tools/cli/compare_outputs_test.sh PROGRAM SCRIPT: the byte-identical proof
# (tools/dev/compare-outputs) itself: the program compared with itself is identical, and a program
# whose completion script has one line more is caught, named, and fails the comparison. Then, with
# SHADEBOOK_COMPARE_OLD naming an earlier build's program, this build against it, in full.
set -u
exe=$(realpath "$1") script=$2
scratch=$(mktemp -d "${TMPDIR:-/tmp}/shadebook-compare-test-XXXXXX")
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$script" --quick "$exe" "$exe" "$scratch/same" >"$scratch/same.log" 2>&1 || { cat "$scratch/same.log"; fail "the program differs from itself"; }
grep -q "files identical" "$scratch/same.log" || fail "no verdict: $(cat "$scratch/same.log")"

# Where a build puts the program, so that its source tree is $scratch.
changed=$scratch/build/tools/cli/shadebook
mkdir -p "$(dirname "$changed")"
cat >"$changed" <<WRAPPER
#!/bin/sh
if [ "\$1" = completion ] && [ "\$2" = bash ]; then "$exe" "\$@"; echo "# one line more"; exit 0; fi
exec "$exe" "\$@"
WRAPPER
chmod +x "$changed"
"$script" --quick "$exe" "$changed" "$scratch/changed" >"$scratch/changed.log" 2>&1
status=$?
[[ $status -eq 1 ]] || { cat "$scratch/changed.log"; fail "a changed output gave exit status $status, not 1"; }
grep -q '^differs: [0-9]*-completion.stdout$' "$scratch/changed.log" || { cat "$scratch/changed.log"; fail "the changed file is not named"; }
[[ $(grep -c '^differs: ' "$scratch/changed.log") -eq 1 ]] || { cat "$scratch/changed.log"; fail "more than the changed file differs"; }

if [[ -n ${SHADEBOOK_COMPARE_OLD:-} ]]; then
  "$script" "$SHADEBOOK_COMPARE_OLD" "$exe" "$scratch/full" || fail "outputs differ from $SHADEBOOK_COMPARE_OLD's"
else
  echo "SHADEBOOK_COMPARE_OLD is not set: the full comparison with an earlier build is not run"
fi
echo "ok"
