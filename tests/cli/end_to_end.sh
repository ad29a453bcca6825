#!/usr/bin/env bash
# End-to-end checks of the bumpsim executable: every bad input gets a one-line
# error naming the problem, a non-zero exit status, and leaves no output file.
# Usage: BUMPSIM=path/to/bumpsim bash end_to_end.sh
set -uo pipefail
: "${BUMPSIM:?set BUMPSIM to the bumpsim executable}"

data=$(cd "$(dirname "$0")/../data" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
in="$work/in"
out="$work/out"
mkdir -p "$in" "$out"
failures=0
checks=0

fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# expect_error <name> <expected exit> <text the message must contain> -- args...
expect_error() {
  local name=$1 want_status=$2 want_text=$3
  shift 4
  checks=$((checks + 1))
  rm -rf "$out" && mkdir -p "$out"
  local status=0
  timeout 120 "$BUMPSIM" "$@" >"$work/stdout" 2>"$work/stderr" || status=$?
  local lines
  lines=$(wc -l <"$work/stderr")
  if [[ $status -ne $want_status ]]; then
    fail "$name: exit status $status, expected $want_status ($(cat "$work/stderr"))"
  elif [[ $lines -ne 1 ]]; then
    fail "$name: expected a one-line error, got $lines lines: $(cat "$work/stderr")"
  elif ! grep -q '^bumpsim: error: ' "$work/stderr"; then
    fail "$name: message lacks the 'bumpsim: error:' prefix: $(cat "$work/stderr")"
  elif ! grep -qF -- "$want_text" "$work/stderr"; then
    fail "$name: message does not mention '$want_text': $(cat "$work/stderr")"
  elif [[ -n $(ls -A "$out") ]]; then
    fail "$name: left output behind: $(ls -A "$out")"
  fi
}

expect_ok() {
  local name=$1
  shift
  checks=$((checks + 1))
  if ! "$BUMPSIM" "$@" >"$work/stdout" 2>"$work/stderr"; then
    fail "$name: failed: $(cat "$work/stderr")"
    return 1
  fi
}

# --- fixtures, made with bumpsim itself and printf ---------------------------
printf '{"memory_system": {"kind": "shared", "l1_ways": 0}}\n' >"$in/ms_bad.json"
printf '{"microarchitecture": {"pipes": 2}, "memory_system": {"kind": "shared", "layout": "morton"}}\n' >"$in/ms_shared.json"
expect_ok "gray png" render --scene flat --bump ripples --size 32x32 --method blinn \
  --out "$in/gray.png"
expect_ok "normal map" normal-map --bump bricks --map-size 32x32 --out "$in/normal.png"
printf 'P2\n4 2\n10\n0 1 2 3\n4 5 6 10\n' >"$in/ok.pgm"
head -c 60 "$in/gray.png" >"$in/truncated.png"
{ head -c 33 "$in/gray.png"; head -c 400 /dev/urandom; } >"$in/corrupt.png"
printf 'GIF89a not an image' >"$in/text.gif"
: >"$in/empty.png"
printf 'P5\n10000 10\n255\n' >"$in/huge.pgm"
printf 'P5\n4 4\n255\nabc' >"$in/short.pgm"
printf 'P2\n2 1\n255\n0 300\n' >"$in/over.pgm"
printf 'P2\nfour 2\n255\n' >"$in/badheader.pgm"
printf 'P2\n0 4\n255\n' >"$in/zero.pgm"

r=(render --scene flat --method all --out "$out/r.png")

# --- usage ------------------------------------------------------------------
expect_error "no subcommand" 2 "subcommand" --
expect_error "unknown option" 2 "--frobnicate" -- render --frobnicate
expect_error "unknown scene" 2 "cube" -- render --scene cube --out "$out/r.png"
expect_error "unknown method" 2 "phong" -- render --method phong --out "$out/r.png"
expect_error "unknown filter" 2 "laplace" -- render --filter laplace --out "$out/r.png"
expect_error "two bump sources" 2 "excludes" -- render --bump noise --height-map "$in/ok.pgm" --out "$out/r.png"

# --- numbers ----------------------------------------------------------------
expect_error "non-numeric scale" 2 "'abc' is not a number" -- "${r[@]}" --bump-scale abc
expect_error "scale out of range" 2 "--bump-scale" -- "${r[@]}" --bump-scale 1e6
expect_error "nan shininess" 2 "'nan' is not a finite number" -- "${r[@]}" --shininess nan
expect_error "inf ambient" 2 "--ambient" -- "${r[@]}" --ambient inf
expect_error "ambient out of range" 2 "--ambient: 2 is outside [0, 1]" -- "${r[@]}" --ambient 2
expect_error "negative specular" 2 "--specular" -- "${r[@]}" --specular -0.5
expect_error "shininess below 1" 2 "--shininess" -- "${r[@]}" --shininess 0.5
expect_error "two-component light" 2 "expected three numbers" -- "${r[@]}" --light 1,2
expect_error "zero light" 2 "zero length" -- "${r[@]}" --light 0,0,0
expect_error "nan light" 2 "--light" -- "${r[@]}" --light nan,0,1
expect_error "inf point light" 2 "--point-light" -- "${r[@]}" --point-light 1,inf,1
expect_error "light and point light" 2 "excludes" -- "${r[@]}" --light 0,0,1 --point-light 0,0,5
expect_error "size syntax" 2 "expected a size WxH" -- render --size 512 --out "$out/r.png"
expect_error "zero size" 2 "outside 1x1" -- render --size 0x10 --out "$out/r.png"
expect_error "size beyond limit" 2 "8192x8192" -- render --size 9000x100 --out "$out/r.png"
expect_error "flat size mismatch" 2 "one pixel per texel" -- render --scene flat --height-map "$in/ok.pgm" --size 8x8 --out "$out/r.png"
expect_error "map size with file" 2 "--map-size" -- render --height-map "$in/ok.pgm" --map-size 8x8 --out "$out/r.png"
expect_error "output format" 2 "must end in .png or .pfm" -- render --out "$out/r.jpg"

# --- files ------------------------------------------------------------------
expect_error "missing file" 1 "'$in/nope.png': cannot open" -- "${r[@]}" --height-map "$in/nope.png"
expect_error "empty file" 1 "'$in/empty.png'" -- "${r[@]}" --height-map "$in/empty.png"
expect_error "unsupported format" 1 "not a PNG" -- "${r[@]}" --height-map "$in/text.gif"
expect_error "truncated png" 1 "'$in/truncated.png'" -- "${r[@]}" --height-map "$in/truncated.png"
expect_error "corrupt png" 1 "'$in/corrupt.png'" -- "${r[@]}" --height-map "$in/corrupt.png"
expect_error "rgb as height map" 1 "grayscale" -- "${r[@]}" --height-map "$in/normal.png"
expect_error "gray as normal map" 1 "'$in/gray.png'" -- "${r[@]}" --normal-map "$in/gray.png"
expect_error "huge pgm" 1 "8192x8192" -- "${r[@]}" --height-map "$in/huge.pgm"
expect_error "short pgm" 1 "truncated" -- "${r[@]}" --height-map "$in/short.pgm"
expect_error "pgm sample over maxval" 1 "maxval" -- "${r[@]}" --height-map "$in/over.pgm"
expect_error "pgm bad header" 1 "'$in/badheader.pgm'" -- "${r[@]}" --height-map "$in/badheader.pgm"
expect_error "pgm zero width" 1 "'$in/zero.pgm'" -- "${r[@]}" --height-map "$in/zero.pgm"
expect_error "back-facing normal" 1 "points into the surface" -- "${r[@]}" --normal-map "$data/backfacing_normal_map.png"
expect_error "missing output dir" 1 "cannot write" -- render --scene flat --bump noise --size 16x16 --out "$out/no/such/dir/r.png"

# --- datapath parameters and the precision study -----------------------------
printf '{"light_unit": {"interp_bitz": 18}}' >"$in/unknown_key.json"
printf '{"light_unit": {"renormalize": "table", "domain": "angle"}}' >"$in/inconsistent.json"
printf '{"angular_unit": {"angle_bits": "twelve"}}' >"$in/wrong_type.json"
printf '{"angular_unit": {"angle_bits": 20, "cos_addr_bits": 16, "cos_entry_bits": 24}}' >"$in/huge_tables.json"
printf '{"light_unit": ' >"$in/broken.json"
expect_error "params unknown key" 2 "light_unit.interp_bitz: unknown key" -- params --params "$in/unknown_key.json"
expect_error "params inconsistent" 2 "light_unit.renormalize" -- params --params "$in/inconsistent.json"
expect_error "params wrong type" 2 "angular_unit.angle_bits: expected an integer" -- params --params "$in/wrong_type.json"
expect_error "params tables too large" 2 "exceeds the limit" -- params --params "$in/huge_tables.json"
expect_error "params broken json" 2 "'$in/broken.json': not valid JSON" -- params --params "$in/broken.json"
expect_error "params missing file" 1 "cannot open" -- params --params "$in/none.json"
expect_error "fixed with blinn" 2 "angular method" -- render --impl fixed --method blinn --out "$out/r.png"
expect_error "params without fixed" 2 "--impl fixed" -- render --params "$in/inconsistent.json" --out "$out/r.png"
expect_error "fixed bad params" 2 "light_unit.renormalize" -- render --impl fixed --params "$in/inconsistent.json" --out "$out/r.png"
expect_error "tables shininess" 2 "--shininess" -- tables --shininess 0 --out-dir "$out/t"
expect_error "sweep syntax" 2 "--sweep" -- precision --sweep angular_unit.angle_bits --out-dir "$out/p"
expect_error "sweep unknown key" 2 "unknown parameter" -- precision --sweep angular_unit.angel_bits=8:9 --out-dir "$out/p"
expect_error "sweep invalid point" 2 "angular_unit.cos_addr_bits" -- precision --sweep angular_unit.cos_addr_bits=9:11 --out-dir "$out/p"
expect_error "study size" 2 "--size" -- precision --size 5000x10 --out-dir "$out/p"

# --- successful runs write whole files --------------------------------------
rm -rf "$out" && mkdir -p "$out"
if expect_ok "pgm on flat" render --scene flat --height-map "$in/ok.pgm" --method all --out "$out/r.pfm"; then
  for m in blinn peercy angular; do
    [[ -f $out/r-$m.pfm ]] || fail "pgm on flat: missing r-$m.pfm"
  done
  header=$(head -c 12 "$out/r-blinn.pfm" | tr '\n' ' ')
  [[ $header == "Pf 4 2 -1.0 " ]] || fail "pfm header is '$header'"
  size=$(stat -c %s "$out/r-blinn.pfm")
  [[ $size -eq $((12 + 4 * 2 * 4)) ]] || fail "pfm size $size"
  grep -q "peercy" "$work/stdout" || fail "summary lacks the peercy row"
  [[ -z $(find "$out" -name '*.tmp.*') ]] || fail "temporary files left behind"
fi
expect_ok "normal map on sphere" render --scene sphere --normal-map "$in/normal.png" --size 64x64 \
  --method angular --out "$out/n.png"
[[ -f $out/n.png ]] || fail "normal map render wrote no file"
expect_ok "params" params --out "$out/params.json"
grep -q '"total_table_bytes"' "$work/stdout" || fail "params output lacks total_table_bytes"
expect_ok "params round trip" params --params "$out/params.json"
echo '{"angular_unit": {"angle_bits": 14}}' > "$in/angle14.json"
expect_ok "params describe" params --describe --params "$in/angle14.json"
grep -Eq '^angular_unit\.angle_bits +bits +14 +hardware +range \[6, 20\]' "$work/stdout" ||
  fail "params --describe lacks angle_bits with the file's value 14"
expect_error "params markdown alone" 2 "--markdown: only with --describe" -- params --markdown
expect_error "params describe out" 2 "writes no --out file" -- params --describe --out "$out/p.json"
expect_ok "tables" tables --out-dir "$out/tables"
[[ $(grep -vc '^//' "$out/tables/bm_cos.memh") -eq 1024 ]] || fail "bm_cos.memh does not hold 1024 entries"
expect_ok "angular map" angular-map --bump noise --map-size 16x8 --out "$out/tex.memh"
[[ $(grep -vc '^//' "$out/tex.memh") -eq 128 ]] || fail "tex.memh does not hold 128 texels"
expect_ok "render fixed" render --impl fixed --scene flat --bump ripples --size 32x32 --out "$out/fixed.png"
grep -q "within 1 LSB" "$work/stdout" || fail "render --impl fixed prints no error summary"
expect_ok "precision" precision --size 32x32 --sweep angular_unit.cos_addr_bits=7:8 --out-dir "$out/study"
for f in precision.csv precision.json precision_vs_bits.svg precision_vs_table_bytes.svg; do
  [[ -s $out/study/$f ]] || fail "precision did not write $f"
done
[[ $(wc -l <"$out/study/precision.csv") -eq 3 ]] || fail "precision.csv should hold a header and 2 points"
grep -q '"filter": "trilinear/angle"' "$out/study/precision.json" ||
  fail "precision.json lacks the texture-filtering comparison"
# Error maps, scene choice, weights and targets; a proposal that is rendered.
expect_ok "precision maps" precision --size 24x24 --scenes sphere,flat --weights 1,3 \
  --target psnr=40 --target within1=95 --sweep angular_unit.cos_addr_bits=7,8 \
  --maps "$out/maps" --out-dir "$out/study"
for f in sphere-bricks-error.png sphere-bricks-error.pfm sphere-bricks-mask.png flat-bricks-error.png maps.svg; do
  [[ -s $out/maps/cos_addr_bits=7/$f ]] || fail "precision --maps did not write cos_addr_bits=7/$f"
done
grep -q "pooled with weights 1,3" "$work/stdout" || fail "precision does not say how it pooled"
grep -q "signed error histogram" "$work/stdout" || fail "precision prints no error histogram"
grep -q '"mean_signed_lsb"' "$out/study/precision.json" || fail "precision.json lacks the bias"
grep -q '"psnr_db": "inf"' "$out/study/precision.json" && fail "precision.json holds \"inf\" for a number"
expect_ok "precision propose" precision --size 16x16 --scenes flat --target within1=95 --propose \
  --out-dir "$out/study"
grep -q "meets the targets" "$work/stdout" || fail "precision --propose does not report its rendered proposal"
[[ -s $out/study/proposal.json ]] || fail "precision --propose wrote no proposal.json"
expect_ok "propose round trip" params --params "$out/study/proposal.json"
expect_error "precision scene" 2 "'cube' is not a standard scene" -- precision --scenes sphere,cube --out-dir "$out/p"
expect_error "precision weights" 2 "2 weights for 1 scenes" -- precision --scenes sphere --weights 1,2 --out-dir "$out/p"
expect_error "precision target" 2 "unknown target 'speed'" -- precision --target speed=3 --out-dir "$out/p"
expect_error "precision target value" 2 "'x' is not a number" -- precision --target psnr=x --out-dir "$out/p"
expect_error "propose sweep" 2 "takes no --sweep" -- precision --propose --sweep angular_unit.angle_bits=8:9 --out-dir "$out/p"
expect_error "precision material" 2 "--shininess" -- precision --shininess -1 --out-dir "$out/p"
expect_ok "help" render --help
grep -q -- "--light-vector" "$work/stdout" || fail "render --help does not list --light-vector"

# --- bumpsim simulate ----------------------------------------------------------
sim=(simulate --size 48x48 --image "$out/s.png" --report "$out/s.json")
printf '{"microarchitecture": {"l2_latencyy": 3}}' >"$in/sim_unknown.json"
printf '{"microarchitecture": {"a1_latency": 0}}' >"$in/sim_zero_latency.json"
printf '{"microarchitecture": {"a3_fifo_depth": -2}}' >"$in/sim_negative_depth.json"
printf '{"microarchitecture": {"memory_bytes_per_cycle": 0}}' >"$in/sim_zero_rate.json"
printf '{"microarchitecture": {"sink_ready_probability": 0}}' >"$in/sim_never_ready.json"
printf '{"angular_unit": {"output_bits": 10}}' >"$in/sim_10bit.json"
printf '{"microarchitecture": {"pipes": 2, "sink_ready_probability": 0.6, "a3_fifo_depth": 2}}' >"$in/sim_squeezed.json"
mkdir -p "$work/dir.vcd"
expect_error "simulate unknown key" 2 "microarchitecture.l2_latencyy: unknown key" -- "${sim[@]}" --config "$in/sim_unknown.json"
expect_error "simulate zero latency" 2 "microarchitecture.a1_latency" -- "${sim[@]}" --config "$in/sim_zero_latency.json"
expect_error "simulate negative depth" 2 "microarchitecture.a3_fifo_depth" -- "${sim[@]}" --config "$in/sim_negative_depth.json"
expect_error "simulate zero rate" 2 "microarchitecture.memory_bytes_per_cycle" -- "${sim[@]}" --config "$in/sim_zero_rate.json"
expect_error "simulate sink never ready" 2 "microarchitecture.sink_ready_probability" -- "${sim[@]}" --config "$in/sim_never_ready.json"
expect_error "simulate broken config" 2 "'$in/broken.json': not valid JSON" -- "${sim[@]}" --config "$in/broken.json"
expect_error "simulate missing config" 1 "cannot open" -- "${sim[@]}" --config "$in/none.json"
expect_error "simulate unknown mode" 2 "--mode" -- "${sim[@]}" --mode fast
if expect_ok "simulate shared memory with intervals" "${sim[@]}" --config "$in/ms_shared.json" \
  --intervals "$work/i.csv" --intervals-svg "$work/i.svg"; then
  grep -q "memory system (shared)" "$work/stdout" || fail "shared memory: no memory-system lines"
  grep -q "^  verdict: " "$work/stdout" || fail "shared memory: no verdict"
  head -1 "$work/i.csv" | grep -q "^start_cycle,end_cycle,fragments_done" || fail "intervals: bad header"
  grep -q "<svg" "$work/i.svg" || fail "intervals: no SVG"
fi
if expect_ok "flat bricks" render --scene flat --bump bricks --map-size 8x8 --method blinn --out "$work/fb.png"; then
  grep -q "warning: flat, every gradient is 0" "$work/stdout" || fail "flat bricks at 8x8: no warning"
fi
if expect_ok "bricks with relief" render --scene flat --bump bricks --map-size 64x64 --method blinn --out "$work/fb.png"; then
  grep -q "warning: flat" "$work/stdout" && fail "bricks at 64x64 are not flat"
fi
expect_error "simulate window without trace" 2 "--trace" -- "${sim[@]}" --trace-window 0:100
expect_error "simulate trace without window" 2 "--trace-window" -- "${sim[@]}" --trace "$out/t.vcd"
expect_error "simulate window syntax" 2 "--trace-window" -- "${sim[@]}" --trace "$out/t.vcd" --trace-window 100-200
expect_error "simulate window negative" 2 "--trace-window" -- "${sim[@]}" --trace "$out/t.vcd" --trace-window -5:10
expect_error "simulate window empty" 2 "A must be less than B" -- "${sim[@]}" --trace "$out/t.vcd" --trace-window 200:100
expect_error "simulate window too long" 2 "at most 1000000" -- "${sim[@]}" --trace "$out/t.vcd" --trace-window 0:1000001
expect_error "simulate trace extension" 2 "must end in .vcd" -- "${sim[@]}" --trace "$out/t.txt" --trace-window 0:10
expect_error "simulate window after the run" 2 "starts after the run" -- "${sim[@]}" --trace "$out/t.vcd" --trace-window 100000000:100000010 --report "$out/r.json"
expect_error "simulate intervals extension" 2 "must end in .csv" -- "${sim[@]}" --intervals "$out/i.txt"
expect_error "simulate intervals-svg extension" 2 "must end in .svg" -- "${sim[@]}" --intervals-svg "$out/i.png"
expect_error "simulate interval not of 16" 2 "multiple of 16" -- "${sim[@]}" --intervals "$out/i.csv" --interval 100
expect_error "memory system l1 ways" 2 "memory_system.l1_ways" -- "${sim[@]}" --config "$in/ms_bad.json"
expect_error "simulate image format" 2 "must end in .png or .pfm" -- simulate --size 48x48 --image "$out/s.jpg"
expect_error "simulate 10-bit png" 2 "cannot hold 10-bit" -- "${sim[@]}" --config "$in/sim_10bit.json"
expect_error "simulate same file twice" 2 "name the same file" -- simulate --size 48x48 --image "$out/s.png" --report "$out/s.png"
expect_error "simulate bad scene option" 2 "--ambient" -- "${sim[@]}" --ambient 2
expect_error "simulate missing output dir" 1 "cannot write" -- "${sim[@]}" --trace "$out/no/such/dir/t.vcd" --trace-window 0:10
expect_error "simulate unwritable trace" 1 "cannot write" -- "${sim[@]}" --trace "$work/dir.vcd" --trace-window 0:10

rm -rf "$out" && mkdir -p "$out"
if expect_ok "simulate" simulate --size 48x48 --image "$out/s.png" --report "$out/s.json" \
  --trace "$out/s.vcd" --trace-window 10:200; then
  grep -q "fragments/cycle" "$work/stdout" || fail "simulate prints no throughput"
  grep -q "stall cycles" "$work/stdout" || fail "simulate prints no stage table"
  [[ ! -s $work/stderr ]] || fail "a quick simulate wrote to stderr: $(cat "$work/stderr")"
  grep -q '"cycles"' "$out/s.json" || fail "simulate report lacks cycles"
  grep -q '"microarchitecture"' "$out/s.json" || fail "simulate report lacks the parameters"
  grep -q 'pipe0' "$out/s.vcd" || fail "simulate trace lacks pipe0"
  grep -q '^\$enddefinitions' "$out/s.vcd" || fail "simulate trace has no VCD header"
  [[ -z $(find "$out" -name '*.tmp.*') ]] || fail "simulate left temporary files"
fi
expect_ok "render fixed for simulate" render --impl fixed --size 48x48 --ambient 0.05 --specular 0.3 \
  --out "$out/r.png"
cmp -s "$out/s.png" "$out/r.png" || fail "simulate --image differs from render --impl fixed"
if expect_ok "simulate pfm squeezed" simulate --scene torus --bump noise --size 40x30 \
  --config "$in/sim_squeezed.json" --image "$out/s.pfm" --mode loose --compare-modes; then
  grep -q "approximate" "$work/stdout" || fail "simulate --mode loose does not say it is approximate"
  grep -q "loose cycle error" "$work/stdout" || fail "simulate --compare-modes prints no error"
fi
expect_ok "render fixed pfm for simulate" render --impl fixed --scene torus --bump noise --size 40x30 \
  --params "$in/sim_squeezed.json" --ambient 0.05 --specular 0.3 --out "$out/r.pfm"
cmp -s "$out/s.pfm" "$out/r.pfm" || fail "simulate --image .pfm differs from render --impl fixed"
printf '{"microarchitecture": {"pipes": 4, "memory_latency": 200}}\n' >"$in/sim_latency.json"
if expect_ok "simulate what-if" simulate --size 48x48 --config "$in/sim_latency.json" --what-if \
  --report "$out/w.json"; then
  grep -A1 "what if" "$work/stdout" | grep -q "half the memory latency" ||
    fail "simulate --what-if does not rank half the latency first on a latency-bound frame"
  grep -q '"what_if"' "$out/w.json" || fail "simulate --what-if report lacks what_if"
fi
if expect_ok "simulate heat map" simulate --size 48x48 --config "$in/sim_latency.json" \
  --heat-map "$out/h.png" --report "$out/h.json"; then
  grep -q "heat map: latency" "$work/stdout" || fail "simulate --heat-map prints no scale"
  grep -q '"p99"' "$out/h.json" || fail "simulate report lacks the latency percentiles"
  [[ $(head -c 8 "$out/h.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] ||
    fail "simulate --heat-map wrote no PNG"
fi
expect_error "heat map too large" 2 "--heat-map: the frame is 4097x4097" -- \
  simulate --size 4097x4097 --heat-map "$out/h.png" --report "$out/h.json"
expect_error "heat map not png" 2 "--heat-map: '$out/h.jpg' must end in .png" -- \
  simulate --size 16x16 --heat-map "$out/h.jpg"
expect_error "html not .html" 2 "--html: '$out/r.htm' must end in .html" -- \
  simulate --size 16x16 --html "$out/r.htm"
expect_error "html into a missing folder" 1 "cannot write (--html): No such file or directory" -- \
  simulate --size 16x16 --report "$out/r.json" --html "$out/missing/r.html"
expect_error "what-if of a path" 2 "--what-if: reruns one frame" -- \
  simulate --scene sphere --size 16x16 --frames 2 --what-if --report "$out/w.json"
expect_ok "simulate help" simulate --help
grep -q -- "--trace-window" "$work/stdout" || fail "simulate --help does not list --trace-window"

# --- camera paths ---------------------------------------------------------------
expect_error "orbit of one frame" 2 "--orbit: needs --frames" -- \
  render --scene sphere --size 16x16 --orbit 90 --out "$out/o.png"
expect_error "camera of three numbers" 2 "--camera: expected eye,target,up" -- \
  simulate --scene sphere --size 16x16 --camera 1,2,3 --image "$out/o.png"
expect_error "trace of a path" 2 "--trace: traces one frame" -- \
  simulate --scene sphere --size 16x16 --frames 2 --trace "$out/t.vcd" --trace-window 0:10
if expect_ok "simulate orbit" simulate --scene torus --size 32x32 --frames 3 --orbit 90 \
  --image "$out/frame.png" --report "$out/orbit.json"; then
  for k in 0000 0001 0002; do
    [[ -s $out/frame_$k.png ]] || fail "simulate orbit: no $out/frame_$k.png"
  done
  grep -q '^bumpsim simulate: total 3 frames' "$work/stdout" ||
    fail "simulate orbit: no total line: $(tail -2 "$work/stdout")"
  grep -q '"frames": 3' "$out/orbit.json" || fail "simulate orbit: the report has no total"
fi

# --- outputs: all or none, whatever ends the run --------------------------------
# run_status <args...>: runs bumpsim, sets $status; stdout and stderr in $work.
run_status() {
  checks=$((checks + 1))
  status=0
  timeout 120 "$BUMPSIM" "$@" >"$work/stdout" 2>"$work/stderr" || status=$?
}
no_temporaries() {
  local left
  left=$(find "$out" -name '*.tmp.*')
  [[ -z $left ]] || fail "$1: temporaries left behind: $left"
}
# interrupt <name> <pattern> -- args...: starts bumpsim in the background,
# sends SIGTERM once a file matching <pattern> appears in $out (the outputs
# are being written), and expects death by the signal with nothing left.
interrupt() {
  local name=$1 pattern=$2
  shift 3
  checks=$((checks + 1))
  rm -rf "$out" && mkdir -p "$out"
  "$BUMPSIM" "$@" >"$work/stdout" 2>"$work/stderr" &
  local pid=$! k
  for ((k = 0; k < 1000; ++k)); do
    [[ -n $(find "$out" -name "$pattern" -print -quit) ]] && break
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.01
  done
  [[ -n $(find "$out" -name "$pattern" -print -quit) ]] || fail "$name: no $pattern appeared"
  kill -TERM "$pid" 2>/dev/null
  local status=0
  wait "$pid" || status=$?
  [[ $status -eq 143 ]] || fail "$name: exit status $status, expected 143 (SIGTERM)"
  [[ -z $(ls -A "$out") ]] || fail "$name: left output behind: $(ls -A "$out" | head -5 | tr '\n' ' ')"
}
interrupt "render interrupted while writing" '*.tmp.*' -- \
  render --scene sphere --size 128x128 --frames 100 --orbit 360 --method all --out "$out/o.png"
interrupt "simulate interrupted while tracing" '*.tmp.*.vcd' -- \
  simulate --size 64x64 --image "$out/i.png" --report "$out/r.json" \
  --trace "$out/t.vcd" --trace-window 0:1000000

# A failed run leaves the files that were there before it as they were.
rm -rf "$out" && mkdir -p "$out"
echo old >"$out/x-blinn.png"
mkdir "$out/x-angular.png"
run_status render --scene flat --map-size 16x16 --method all --out "$out/x.png"
[[ $status -eq 1 ]] || fail "render onto a directory: exit status $status"
grep -qF "'$out/x-angular.png': cannot write: Is a directory" "$work/stderr" ||
  fail "render onto a directory: $(cat "$work/stderr")"
[[ $(cat "$out/x-blinn.png") == old ]] || fail "a failed render replaced or removed x-blinn.png"
[[ ! -e $out/x-peercy.png ]] || fail "a failed render left x-peercy.png"
no_temporaries "render onto a directory"
rm -rf "$out" && mkdir -p "$out" "$out/t.vcd"
echo old >"$out/s.png"
echo old >"$out/s.json"
run_status simulate --size 16x16 --image "$out/s.png" --report "$out/s.json" \
  --trace "$out/t.vcd" --trace-window 0:10
[[ $status -eq 1 ]] || fail "simulate trace onto a directory: exit status $status"
[[ $(cat "$out/s.png") == old && $(cat "$out/s.json") == old ]] ||
  fail "a failed simulate replaced or removed the old image or report"
no_temporaries "simulate trace onto a directory"

# precision: all four files or none, and the reason when one fails.
rm -rf "$out" && mkdir -p "$out/p/precision_vs_table_bytes.svg"
run_status precision --size 16x16 --out-dir "$out/p"
[[ $status -eq 1 ]] || fail "precision onto a directory: exit status $status"
grep -qF "precision_vs_table_bytes.svg': cannot write (--out-dir): Is a directory" "$work/stderr" ||
  fail "precision onto a directory: $(cat "$work/stderr")"
[[ ! -e $out/p/precision.csv && ! -e $out/p/precision.json ]] ||
  fail "precision left $(ls "$out/p" | tr '\n' ' ')"
# A file size limit stands in for a full disk: precision.csv fits in 8 KiB,
# precision.json does not; SIGXFSZ is ignored, so write() fails with EFBIG.
rm -rf "$out" && mkdir -p "$out/p"
checks=$((checks + 1))
status=0
(trap '' XFSZ && ulimit -f 8 && exec "$BUMPSIM" precision --size 16x16 --out-dir "$out/p") \
  >"$work/stdout" 2>"$work/stderr" || status=$?
[[ $status -eq 1 ]] || fail "precision on a full disk: exit status $status"
grep -qF "precision.json': cannot write: File too large" "$work/stderr" ||
  fail "precision on a full disk gives no reason: $(cat "$work/stderr")"
[[ -z $(ls -A "$out/p") ]] || fail "precision on a full disk left $(ls -A "$out/p" | tr '\n' ' ')"
checks=$((checks + 1))
status=0
(trap '' XFSZ && ulimit -f 1 && exec "$BUMPSIM" params --out "$out/params.json") \
  >"$work/stdout" 2>"$work/stderr" || status=$?
[[ $status -eq 1 ]] || fail "params --out on a full disk: exit status $status"
grep -qF "params.json': cannot write: File too large" "$work/stderr" ||
  fail "params --out on a full disk gives no reason: $(cat "$work/stderr")"

# An output never replaces an input of the same run.
rm -rf "$out" && mkdir -p "$out"
cp "$in/gray.png" "$out/m.png"
printf '{}' >"$out/c.json"
run_status render --scene plane --size 16x16 --height-map "$out/m.png" --method blinn --out "$out/./m.png"
[[ $status -eq 2 ]] || fail "render over its height map: exit status $status"
grep -qF "is the input of --height-map" "$work/stderr" || fail "render over its input: $(cat "$work/stderr")"
cmp -s "$in/gray.png" "$out/m.png" || fail "render overwrote its height map"
run_status simulate --size 16x16 --config "$out/c.json" --report "$out/c.json"
[[ $status -eq 2 ]] || fail "simulate over its config: exit status $status"
grep -qF "'$out/c.json' is the input of --config" "$work/stderr" ||
  fail "simulate over its config: $(cat "$work/stderr")"
[[ $(cat "$out/c.json") == '{}' ]] || fail "simulate overwrote its config"
run_status angular-map --height-map "$out/m.png" --out "$out/m.png"
[[ $status -eq 2 ]] || fail "angular-map over its input: exit status $status"

# Output names that say what the bytes are.
expect_error "normal-map as pfm" 2 "--out: '$out/n.pfm' must end in .png" -- \
  normal-map --bump bricks --map-size 8x8 --out "$out/n.pfm"
expect_error "normal-map as text" 2 "must end in .png" -- normal-map --map-size 8x8 --out "$out/n.txt"
expect_error "angular-map as png" 2 "--out: '$out/a.png' must end in .memh" -- \
  angular-map --map-size 8x8 --out "$out/a.png"

# --- parameter files: hostile content ---------------------------------------------
printf '{"host": {"frame_bits": 1e400}}' >"$in/overflow.json"
printf '{"host": {"frame_bits": 12, "frame_bits": 13}}' >"$in/duplicate.json"
printf '{"microarchitecture": {"seed": 18446744073709551615}}' >"$in/uint64.json"
{
  printf '{"host": {"frame_bits": ['
  head -c 1000000 /dev/zero | tr '\0' '1' | sed 's/1/1,/g'
  printf '1]}}'
} >"$in/huge_array.json"
{
  printf '{"light_unit": {"vertex_rounding": "'
  head -c 1000000 /dev/zero | tr '\0' 'x'
  printf '"}}'
} >"$in/huge_string.json"
{
  printf '{"host": {"'
  head -c 1000000 /dev/zero | tr '\0' 'k'
  printf '": 1}}'
} >"$in/huge_key.json"
{
  printf '{"host": {"frame_bits": "'
  head -c 1000000 /dev/zero | tr '\0' 'u'
} >"$in/unterminated.json"
expect_error "params number overflow" 2 "'$in/overflow.json': not valid JSON: number overflow" -- \
  params --params "$in/overflow.json"
expect_error "simulate number overflow" 2 "'$in/overflow.json': not valid JSON" -- \
  simulate --size 16x16 --config "$in/overflow.json"
expect_error "params duplicate key" 2 "'$in/duplicate.json': host.frame_bits: duplicate key" -- \
  params --params "$in/duplicate.json"
expect_error "params beyond int64" 2 "microarchitecture.seed: 18446744073709551615 is out of range" -- \
  params --params "$in/uint64.json"
expect_error "params directory" 1 "'$in': cannot read: Is a directory" -- params --params "$in"
# A megabyte where a number belongs is quoted by its first 60 characters.
for f in huge_array huge_string huge_key unterminated; do
  case $f in
    huge_array) want="host.frame_bits: expected an integer, got [1,1,1,1,1,1," ;;
    huge_string) want="light_unit.vertex_rounding: \"xxxxxxxx" ;;
    huge_key) want="host.kkkkkkkk" ;;
    unterminated) want="not valid JSON" ;;
  esac
  expect_error "params $f" 2 "'$in/$f.json': " -- params --params "$in/$f.json"
  grep -qF -- "$want" "$work/stderr" || fail "params $f: $(head -c 300 "$work/stderr")"
  [[ $(wc -c <"$work/stderr") -lt 400 ]] ||
    fail "params $f: a $(wc -c <"$work/stderr")-byte message"
done

# --- simulate: configurations whose run time is absurd ---------------------------
printf '{"microarchitecture": {"sink_ready_probability": 1e-9}}' >"$in/sink_1e-9.json"
printf '{"microarchitecture": {"sink_ready_probability": 1e-6}}' >"$in/sink_1e-6.json"
expect_error "simulate absurd sink" 2 "microarchitecture.sink_ready_probability 1e-09: about 1.02e+12 sink cycles expected for 1024 fragments" -- \
  simulate --scene flat --size 32x32 --config "$in/sink_1e-9.json"
grep -qF -- "--allow-long-run" "$work/stderr" || fail "simulate absurd sink: no way out: $(cat "$work/stderr")"
# 420 fragments at 1e-6: 4.2e8 expected cycles, just past the notice (two seconds).
if expect_ok "simulate slow sink" simulate --scene flat --size 20x21 --config "$in/sink_1e-6.json"; then
  grep -q "sink cycles expected for 420 fragments.*this run is long" "$work/stderr" ||
    fail "simulate slow sink: no notice: $(cat "$work/stderr")"
  grep -q "^simulate: .* k fragments" "$work/stderr" ||
    fail "simulate slow sink: no progress: $(cat "$work/stderr")"
fi

# --- sweep: area figures ------------------------------------------------------
printf 'x' >"$in/plain_file"
expect_error "sweep unknown --area" 2 "--area" -- sweep --study "$out/s" --area gates
expect_error "sweep unwritable area cache" 1 "--area-cache" -- sweep --study "$out/s" \
  --area synth --area-cache "$in/plain_file/cache"
# The synthesis through a fake command that counts its runs: two hardware
# configurations (pipes), each in two environments (memory latency), are two
# runs; a second study over the same hardware finds them in the cache.
cat >"$in/fake_synth" <<EOF_FAKE
#!/bin/sh
echo run >>"$in/synth_runs"
pipes=\$(grep -o '"pipes": [0-9]*' "\$2" | tr -dc 0-9)
echo "bm_top \$((50000 * pipes)) \$((900 * pipes)) 44"
EOF_FAKE
chmod +x "$in/fake_synth"
area_study=(--size 16x16 --jobs 1 --sweep microarchitecture.pipes=1,2
            --sweep microarchitecture.memory_latency=10,30 --area synth
            --area-cache "$in/area_cache")
if BM_SYNTH="$in/fake_synth" expect_ok "sweep --area synth" sweep --study "$in/area1" \
  "${area_study[@]}" --pareto x=area_cells,y=gpixels_per_second --pareto-out "$in/pareto.svg"; then
  [[ $(wc -l <"$in/synth_runs") -eq 2 ]] ||
    fail "sweep --area synth: $(wc -l <"$in/synth_runs") synthesis runs for 2 configurations"
  grep -q "Pareto-optimal (least area_cells, most gpixels_per_second)" "$work/stdout" ||
    fail "sweep --area synth: no Pareto front over area_cells: $(cat "$work/stdout")"
  grep -q "area_cells 100000" "$work/stdout" ||
    fail "sweep --area synth: the 2-pipe configuration's cells are not listed: $(cat "$work/stdout")"
fi
if BM_SYNTH="$in/fake_synth" expect_ok "sweep --area synth, cached" sweep --study "$in/area2" \
  "${area_study[@]}" --sweep memory_system.l1_bytes=1024,4096; then
  [[ $(wc -l <"$in/synth_runs") -eq 2 ]] ||
    fail "sweep --area synth, cached: the cached configurations were synthesized again"
  grep -q "0 configuration(s) synthesized, 2 from the cache" "$work/stdout" ||
    fail "sweep --area synth, cached: $(cat "$work/stdout")"
fi
if expect_ok "sweep --area model" sweep --study "$in/area3" --size 16x16 --jobs 1 \
  --sweep microarchitecture.pipes=1,2 --json "$in/area3.json"; then
  jq -e 'all(.[]; .area_cells > 0 and .area_ffs > 0 and .area_levels > 0)' "$in/area3.json" \
    >/dev/null || fail "sweep --area model: a point lacks its area: $(cat "$in/area3.json")"
fi
if expect_ok "sweep --area off" sweep --study "$in/area4" --size 16x16 --jobs 1 --area off \
  --json "$in/area4.json"; then
  jq -e 'all(.[]; .area_cells == null)' "$in/area4.json" >/dev/null ||
    fail "sweep --area off: area figures present"
fi

# --- bumpsim regress (bumpsim-regress, built with the RTL only) -----------------
# --- huge and tiny vectors: normalized without overflow, or refused ---------
for light in 1e155,0,1e155 1e-200,0,1e-200; do
  if expect_ok "light $light" render --scene flat --map-size 16x16 --light "$light" \
    --method blinn --out "$out/light.png"; then
    grep -qF 'light towards (0.707107, 0, 0.707107)' "$work/stdout" ||
      fail "light $light: not normalized: $(head -1 "$work/stdout")"
  fi
done
if expect_ok "simulate huge light" simulate --light 1e200,1e200,1e200 --size 64x64; then
  grep -qF 'light towards (0.57735, 0.57735, 0.57735)' "$work/stdout" ||
    fail "simulate huge light: $(head -1 "$work/stdout")"
fi
expect_error "fixed with a light-vector treatment" 2 "--light-vector exact" -- \
  render --impl fixed --light-vector exact --out "$out/r.png"
expect_error "fixed with angle blending" 2 "--blend angle" -- \
  render --impl fixed --sampler bilinear --blend angle --out "$out/r.png"
if expect_ok "fixed trilinear" render --impl fixed --scene sphere --size 48x48 \
  --sampler trilinear --out "$out/fixed-trilinear.png"; then
  grep -q 'quantization (vs float angular) max   [0-3] LSB' "$work/stdout" ||
    fail "fixed trilinear: $(grep quantization "$work/stdout")"
fi
printf '{"angular_unit": {"sampler": "trilinear"}}' >"$in/trilinear.json"
if expect_ok "simulate trilinear" simulate --config "$in/trilinear.json" --scene sphere \
  --size 48x48 --image "$out/sim-trilinear.png"; then
  expect_ok "render trilinear for simulate" render --impl fixed --params "$in/trilinear.json" \
    --scene sphere --size 48x48 --ambient 0.05 --specular 0.3 --out "$out/ren-trilinear.png"
  cmp -s "$out/sim-trilinear.png" "$out/ren-trilinear.png" ||
    fail "simulate trilinear --image differs from render --impl fixed"
fi
expect_error "supersample range" 2 "--supersample" -- render --supersample 17 --out "$out/r.png"
if expect_ok "filtered render" render --scene sphere --size 32x32 --sampler trilinear \
  --blend angle --supersample 2 --out "$out/f.png"; then
  grep -qF 'sampler trilinear (angle blend), blinn 2x2 supersampled' "$work/stdout" ||
    fail "filtered render: $(head -1 "$work/stdout")"
fi
expect_error "camera beyond 1e15" 2 "within [-1e15, 1e15]" -- \
  render --scene sphere --camera 1e200,0,1e200,0,0,0,0,1,0 --out "$out/r.png"

if [[ ${BM_EXPECT_REGRESS:-0} == 1 ]]; then
  echo '{"angular_unit": {"output_bits": 7}}' >"$in/regress_unbuilt.json"
  echo '{"light_unit": {"domain": "angle"}}' >"$in/regress_angle.json"
  expect_error "regress unbuilt hardware" 2 "no RTL build has this parameter set's hardware" -- \
    regress --scene corners --params "$in/regress_unbuilt.json" --report "$out/r.json"
  # The angle domain at the default L1 latency: no build has it, and none can
  # (its L1 converts every vertex: 3 + 2 * 12 + 3 cycles).
  expect_error "regress angle domain" 2 \
    "none can be built: microarchitecture.l1_latency: 4 is below 30" -- \
    regress --scene corners --params "$in/regress_angle.json"
  expect_error "regress angle domain, verilate" 2 "none can be built" -- \
    regress --scene corners --params "$in/regress_angle.json" --verilate
  # --random-hardware: bad counts and conflicts stop before anything is drawn
  # or written.
  expect_error "regress random hardware 0" 2 "--random-hardware" -- \
    regress --random-hardware 0 --out-dir "$out/rh"
  expect_error "regress random hardware not a number" 2 "--random-hardware" -- \
    regress --random-hardware many --out-dir "$out/rh"
  expect_error "regress random hardware with params" 2 "excludes" -- \
    regress --random-hardware 2 --params "$in/regress_unbuilt.json" --out-dir "$out/rh"
  expect_error "regress random hardware engine" 2 "--engine" -- \
    regress --random-hardware 2 --engine cloud --out-dir "$out/rh"
  expect_error "regress random hardware out-dir" 1 "cannot write (--out-dir)" -- \
    regress --random-hardware 2 --out-dir "$work/missing/deeper/rh"
  expect_error "regress backpressure" 2 "--backpressure: '1.5' is not a probability" -- \
    regress --scene corners --backpressure 1.5
  expect_error "regress backpressure 1" 2 "--backpressure: 1 is outside [0, 1)" -- \
    regress --scene corners --backpressure 1
  expect_error "regress bubbles 1" 2 "--bubbles: 1 is outside [0, 1)" -- \
    regress --scene corners --bubbles 1
  expect_error "regress unknown scene" 2 "--scene" -- regress --scene cube
  expect_error "regress report directory" 1 "cannot write (--report)" -- \
    regress --scene corners --report "$work/missing/r.json"
  if expect_ok "regress corners" regress --scene corners --seeds 2 --backpressure 0.3 \
    --report "$out/regress.json"; then
    grep -q '^PASS: 1560 fragments compared under 2 X seed(s), 0 value mismatches, 0 cycle mismatches' \
      "$work/stdout" ||
      fail "regress corners: $(tail -1 "$work/stdout")"
    grep -q '"clean": true' "$out/regress.json" || fail "regress --report does not say clean"
  fi
  # The angle build's hardware (tb/configs/angle.json) regresses.
  echo '{"light_unit": {"domain": "angle"}, "angular_unit": {"cos_addr_bits": 8},
    "microarchitecture": {"l1_latency": 31, "l1_fifo_depth": 16, "a1_latency": 2,
    "a1_fifo_depth": 3}}' >"$in/regress_angle_build.json"
  if expect_ok "regress angle build" regress --scene corners --seeds 1 --backpressure 0.3 \
    --params "$in/regress_angle_build.json"; then
    grep -q '^PASS: 1560 fragments compared under 1 X seed(s), 0 value mismatches, 0 cycle mismatches' \
      "$work/stdout" ||
      fail "regress angle build: $(tail -1 "$work/stdout")"
  fi
  # A file scene: two materials, the far quad's UVs mirrored, the near quad
  # drawn first, so the late depth test shades fragments it does not write.
  printf 'newmtl near\nNs 200\nKs 0.5 0.5 0.5\nnewmtl far\nNs 10\nKs 0.2 0.2 0.2\n' \
    >"$in/two.mtl"
  {
    echo 'mtllib two.mtl'
    printf 'v %s\n' '0 -1 0.5' '2 -1 0.5' '2 1 0.5' '0 1 0.5' '-1 -1 0' '1 -1 0' '1 1 0' '-1 1 0'
    printf 'vt %s\n' '0 0' '1 0' '1 1' '0 1'
    echo 'vn 0 0 1'
    echo 'usemtl near'
    echo 'f 1/1/1 2/2/1 3/3/1'
    echo 'f 1/1/1 3/3/1 4/4/1'
    echo 'usemtl far'
    echo 'f 5/2/1 6/1/1 7/4/1'
    echo 'f 5/2/1 7/4/1 8/3/1'
  } >"$in/two.obj"
  if expect_ok "regress file scene, late depth" regress --scene "$in/two.obj" --depth late \
    --backpressure 0.5 --size 64x64 --seeds 2; then
    grep -q '^PASS: .* 0 value mismatches, 0 cycle mismatches' "$work/stdout" ||
      fail "regress file scene: $(tail -1 "$work/stdout")"
    grep -q 'depth late: .* overdraw 1\.[0-9]*[1-9]' "$work/stderr" ||
      fail "regress file scene: no overdraw above 1 in: $(cat "$work/stderr")"
  fi
else
  echo "end_to_end: this build has no RTL (BM_BUILD_RTL off), so the regress checks do not run"
  expect_error "regress without the RTL" 1 "bumpsim-regress" -- regress --scene corners
fi

echo "end_to_end: $checks checks, $failures failures"
[[ $failures -eq 0 ]]
