#!/usr/bin/env bash
# scripts/mutate --check on the repository's catalogue: every mutant's find
# text occurs exactly once in today's rtl/, the catalogue holds at least 40
# mutants and the bugs that once escaped; and bad catalogues or options are
# refused with a one-line error and exit status 2.
# Usage: catalogue_test.sh <source dir>
set -uo pipefail
cd "$1"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

out=$(scripts/mutate --check 2>&1)
status=$?
[[ $status -eq 0 ]] || fail "--check exits $status: $out"
count=$(sed -n 's/^mutate: \([0-9]*\) mutants apply to rtl\/.*/\1/p' <<< "$out")
[[ -n $count && $count -ge 40 ]] || fail "the catalogue should hold at least 40 mutants: $out"

listed=$(scripts/mutate --list)
[[ $(wc -l <<< "$listed") -eq $count ]] || fail "--list lists $(wc -l <<< "$listed") mutants, --check $count"
# The escapes: the credit returned from ready, the shallow L1 FIFO, phi
# saturating at +pi, phi = pi for a zero (x, y), the table index past N.
for id in credits_pop_free l1_fifo_shallow a1_phi_saturates a1_zero_xy_phi_pi a3_knot_beyond_last; do
  grep -q "^$id " <<< "$listed" || fail "the catalogue lacks the escape $id"
done
grep -q "^credits_pop_free  *bm_credits.sv  *default  *- " <<< "$listed" || fail "credits_pop_free is not listed as a non-equivalent mutant of bm_credits.sv"
grep -q "^a1_gain_signed  *bm_a1_to_angles.sv  *default  *equivalent " <<< "$listed" || fail "a1_gain_signed is not listed as equivalent"

# refused: ARGS... EXPECTED-MESSAGE-PART
refused() {
  local expect=${*: -1} err status
  err=$(scripts/mutate "${@:1:$#-1}" 2>&1 >/dev/null)
  status=$?
  [[ $status -eq 2 ]] || fail "scripts/mutate ${*:1:$#-1} exits $status, not 2"
  [[ $(wc -l <<< "$err") -eq 1 ]] || fail "scripts/mutate ${*:1:$#-1}: not one line of error: $err"
  [[ $err == *"$expect"* ]] || fail "scripts/mutate ${*:1:$#-1}: '$err' does not say '$expect'"
}
block() {  # id file find
  printf 'id: %s\nfile: %s\nfind: %s\nreplace: X\nwhat: test\n\n' "$1" "$2" "$3"
}
block nowhere bm_credits.sv "this text is in no file" > "$tmp/none.txt"
refused --catalogue "$tmp/none.txt" --check "occurs 0 times in rtl/bm_credits.sv, not once"
# "in_flight_q" is on many lines of bm_credits.sv.
block twice bm_credits.sv "in_flight_q" > "$tmp/many.txt"
refused --catalogue "$tmp/many.txt" --check "times in rtl/bm_credits.sv, not once"
block nofile bm_nothing.sv "x" > "$tmp/nofile.txt"
refused --catalogue "$tmp/nofile.txt" --check "no file rtl/bm_nothing.sv"
{ block same bm_credits.sv "assign count_o = in_flight_q;"; block same bm_credits.sv "assign count_o = in_flight_q;"; } > "$tmp/dup.txt"
refused --catalogue "$tmp/dup.txt" --check "id same given twice"
printf 'id: partial\nfile: bm_credits.sv\nfind: assign count_o = in_flight_q;\nwhat: no replacement\n' > "$tmp/partial.txt"
refused --catalogue "$tmp/partial.txt" --check "mutant partial has no replace"
printf 'id: odd\nfile bm_credits.sv\n' > "$tmp/syntax.txt"
refused --catalogue "$tmp/syntax.txt" --check "line 2: expected 'key: value'"
refused --only no_such_mutant --check "no mutant no_such_mutant"
refused --jobs 0 --check "--jobs wants a positive number"
refused --frobnicate "unknown argument --frobnicate"
# A good one-block catalogue applies (a multi-line find text, \n).
printf 'id: two_lines\nfile: bm_credits.sv\nfind: if (!rst_ni) begin\\n      in_flight_q <= '"'"'0;\nreplace: if (!rst_ni) begin\\n      in_flight_q <= 1;\nwhat: reset value\n' > "$tmp/good.txt"
good=$(scripts/mutate --catalogue "$tmp/good.txt" --check 2>&1) || fail "a good catalogue is refused: $good"
[[ $good == "mutate: 1 mutants apply"* ]] || fail "a good catalogue: $good"

[[ $failures -eq 0 ]] && echo "catalogue_test: all checks passed"
exit $((failures > 0))
