#!/usr/bin/env bash
# scripts/mutate on three mutants of the catalogue, each linted, verilated as
# the default build and regressed: the credit returned from the downstream's
# pop (an escape; it must be caught, by an assertion or a cycle mismatch), the
# A2 response dropped beside another (caught), and the CORDIC gain read as a
# signed number (equivalent: it must survive). Checks the exit status, the
# rows and the score line.
# Usage: three_mutants_test.sh <source dir> <build dir> <out dir>
set -uo pipefail
cd "$1"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

table=$(scripts/mutate --build "$2" --out "$3" --only credits_pop_free --only a2_response_dropped \
          --only a1_gain_signed 2>"$3.progress")
status=$?
echo "$table"
[[ $status -eq 0 ]] || fail "scripts/mutate exits $status (see $3.progress)"
[[ $(grep -c '^[a-z0-9_]* ' <<< "$table") -eq 4 ]] || fail "not a header and three rows"
row() { grep "^$1 " <<< "$table"; }
[[ $(row credits_pop_free) =~ \ caught\ +(assertion|cycle\ mismatch\ at\ stage) ]] ||
  fail "credits_pop_free is not caught by an assertion or a stage's cycles: $(row credits_pop_free)"
[[ $(row a2_response_dropped) == *" caught "* ]] || fail "a2_response_dropped is not caught: $(row a2_response_dropped)"
[[ $(row a1_gain_signed) == *" equivalent "*"top bit is 0"* ]] ||
  fail "a1_gain_signed is not reported equivalent with its reason: $(row a1_gain_signed)"
grep -q "^mutate: 3 mutants: 2 caught, 1 equivalent, 0 survived; score 2/2 non-equivalent caught$" <<< "$table" ||
  fail "the score line"
[[ -f $3/summary.txt ]] && diff -q <(echo "$table") "$3/summary.txt" >/dev/null ||
  fail "summary.txt is not the table printed"
[[ $failures -eq 0 ]] && echo "three_mutants_test: all checks passed"
exit $((failures > 0))
