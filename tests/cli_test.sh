#!/usr/bin/env bash
# End-to-end checks of the wap command line: Table 1 through `wap sea-state --json`,
# the LEV model numbers, CSV outputs, and exit code 2 with a one-line message on bad input.
set -u
src=$1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check() { # name, condition (already evaluated: 0 = ok)
  if [ "$2" -eq 0 ]; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi
}
json_get() { # file key -> value
  python3 -c "import json,sys; v=json.load(open('$1'))['$2']; print(v)"
}
near() { # value target tol
  python3 -c "import sys; sys.exit(0 if abs($1-($2)) <= $3 else 1)"
}

# Table 1: hs_wind -> E_total lambda_E St_w, each to the printed digits.
while read -r hw E lam lamd st std; do
  "$WAP" sea-state --hs-swell 1.5 --hs-wind "$hw" --json > "$tmp/s.json"; rc=$?
  check "sea-state $hw exit 0" $rc
  e=$(json_get "$tmp/s.json" E_total); l=$(json_get "$tmp/s.json" lambda_E); s=$(json_get "$tmp/s.json" St_w)
  python3 -c "import sys; sys.exit(0 if round($e,3)==$E and round($l,$lamd)==$lam and round($s,$std)==$st else 1)"
  check "Table 1 row Hs_W=$hw: E=$e lambda=$l St_w=$s" $?
done <<'ROWS'
0.5 0.156 9.0 1 0.103 3
0.672 0.169 4.98 2 0.12 2
0.993 0.202 2.28 2 0.16 2
1.5 0.281 1.0 1 0.228 3
3.0 0.703 0.25 2 0.437 3
ROWS

for k in E_swell E_wind E_total lambda_E f_eff St_w period df n_bins; do
  python3 -c "import json,sys; sys.exit(0 if '$k' in json.load(open('$tmp/s.json')) else 1)"
  check "sea-state JSON has $k" $?
done

"$WAP" levbm --st 0.437 --json > "$tmp/l.json"
check "levbm exit 0" $?
near "$(json_get "$tmp/l.json" theta0_opt)" 0.4706 0.0047; check "levbm theta0_opt 0.4706" $?
near "$(json_get "$tmp/l.json" CT_opt)" 0.606 0.00606; check "levbm CT_opt 0.606" $?
near "$(json_get "$tmp/l.json" CT_opt_ueff2)" 1.41 0.0141; check "levbm CT_opt_ueff2 1.41" $?

"$WAP" levbm --from 0 --to 0.5 --n 11 --csv "$tmp/lev.csv" > /dev/null
[ "$(wc -l < "$tmp/lev.csv")" -eq 12 ]; check "levbm --csv writes 11 rows and a header" $?

"$WAP" sea-state --case "$src/cases/ss2.toml" --realization 2 --heave "$tmp/h.csv" \
  --spectrum-csv "$tmp/sp.csv" --json > "$tmp/c.json"
check "sea-state --case --heave --spectrum exit 0" $?
[ "$(head -1 "$tmp/h.csv")" = "t,h,hdot,hddot" ]; check "heave CSV header" $?
[ "$(head -1 "$tmp/sp.csv")" = "f,S_swell,S_wind,S_total" ]; check "spectrum CSV header" $?
near "$(json_get "$tmp/c.json" St_w)" 0.228 0.0005; check "ss2.toml gives St_w 0.228" $?

bad() { # expected-substring args...
  local want=$1; shift
  "$WAP" "$@" > "$tmp/out" 2> "$tmp/err"; rc=$?
  [ $rc -eq 2 ] && grep -qF -- "$want" "$tmp/err" && [ "$(wc -l < "$tmp/err")" -eq 1 ]
  check "exit 2 and one line naming '$want' for: $*" $?
}
bad "--hs-wind" sea-state --hs-wind -1
bad "[0, inf)" sea-state --hs-swell -0.5
bad "--gamma-wind" sea-state --gamma-wind 0.5
bad "--fp-swell" sea-state --fp-swell 0
bad "--bogus" sea-state --bogus 1
bad "--st" levbm --st -1
bad "hs_wind" sea-state --hs-swell 0 --hs-wind 0
bad "--advection-form" bench --solver ogrid --around 32 --advection-form advective
bad "--advection" bench --solver ogrid --advection upwind1
# measured spectra: the shipped sample, every record as JSON, and bad input
"$WAP" sea-state --spectrum "$src/assets/spectra/sample_ndbc_swden.txt" --chord 1 --speed 1.5 \
  --record 0 --json > "$tmp/m.json"; check "sea-state --spectrum sample exit 0" $?
python3 -c "
import json,sys; j=json.load(open('$tmp/m.json'))
assert j['format']=='ndbc' and j['records']==8 and len(j['seas'])==8
s=j['seas'][2]; assert s['bimodal'] and s['separation']=='minimum', s
assert 0.08 < s['fitted']['f_eff'] < 0.1 and 0.15 < s['fitted']['St_w'] < 0.22, s['fitted']
" ; check "sea-state --spectrum JSON: 8 records, record 3 bimodal, f_eff and St_w" $?
"$WAP" sea-state --case "$src/cases/measured_sample.toml" --json > "$tmp/mc.json"
check "sea-state --case measured_sample exit 0" $?
python3 -c "
import json; j=json.load(open('$tmp/mc.json'))
assert j['forcing']=='measured' and 0.08 < j['f_eff'] < 0.1 and 0.15 < j['St_w'] < 0.22, j
"; check "measured_sample: f_eff and St_w of record 3" $?
"$WAP" tune --spectrum "$src/assets/spectra/sample_ndbc_swden.txt" --chord 1 --span 1 \
  --speed 1.5 --out "$tmp/tune" > /dev/null; check "tune --out exit 0" $?
python3 -c "
import json; j=json.load(open('$tmp/tune/tune.json'))
r=j['records']; assert len(r)==8
import math
k=r[2]; K=0.28*(2*math.pi*5.5*k['f_eff'])**2
assert abs(k['K']-K) < 1e-9*K and abs(k['K_star_Nm_per_rad']-K*1025*1.5**2/2) < 1e-6*K*1025
assert 0 < j['fixed']['loss'] < 0.5 and r[6]['K_star_Nm_per_rad'] < j['fixed']['K_star_Nm_per_rad'] < r[2]['K_star_Nm_per_rad']
"; check "tune.json: K and K* by hand, the fixed spring between the records" $?
for f in index.html k_star_histogram.png fixed_spring.png; do [ -s "$tmp/tune/$f" ]; check "tune wrote $f" $?; done
bad "--span" tune --spectrum "$src/assets/spectra/sample_ndbc_swden.txt" --span 0
bad "out of range" tune --spectrum "$src/assets/spectra/sample_ndbc_swden.txt" --record 12
bad "out of range" sea-state --spectrum "$src/assets/spectra/sample_ndbc_swden.txt" --record 9
bad "chord" sea-state --spectrum "$src/assets/spectra/sample_ndbc_swden.txt" --chord 0
printf 'f_hz,S_m2_per_hz\n0.1,1\n0.2,-2\n0.3,1\n' > "$tmp/neg.csv"
bad "neg.csv:3: density" sea-state --spectrum "$tmp/neg.csv"
bad "excludes" sea-state --spectrum "$tmp/neg.csv" --hs-wind 1
printf '[sea_state]\nhs_wnd = 1\n' > "$tmp/bad.toml"
bad "did you mean 'hs_wind'" sea-state --case "$tmp/bad.toml"
head -c 300 /dev/urandom > "$tmp/binary.toml"
"$WAP" sea-state --case "$tmp/binary.toml" > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ]; check "binary case file gives exit 2" $?

# wap compare: a history against itself is exact; a malformed history is an input error.
ref="$src/cases/validation/reference/heave_pitch_foil_openfoam_g2.csv"
"$WAP" compare "$ref" "$ref" --from 5 --to 15 --json > "$tmp/c.json"; check "compare exit 0" $?
python3 -c "import json,sys; j=json.load(open('$tmp/c.json')); sys.exit(0 if j['CT']['rel_rms_diff']==0 and abs(j['CT']['mean']-0.1650)<5e-4 and j['CM']['correlation']>0.999999 and j['CM']['extremes']==j['CM']['extremes_ref'] and 5<=j['CM']['extremes']['t_max']<=15 else 1)"
check "compare: the reference against itself (mean C_T 0.1650, no difference, the same peaks)" $?
printf 't,CT\n1,0.5\n2,oops\n' > "$tmp/h.csv"
bad "h.csv:3: column 'CT' is not a finite number" compare "$tmp/h.csv" "$ref"
# wap compare --pieces: a run 50 % off only on [4, 6) puts all of its squared difference there;
# edges out of order are an input error
python3 - "$tmp" <<'PY'
import sys
d = sys.argv[1]
with open(d + "/pc_run.csv", "w") as f, open(d + "/pc_ref.csv", "w") as g:
    f.write("t,CM\n"); g.write("t,CM\n0,1\n10,1\n")
    for k in range(1001):
        t = 0.01 * k
        f.write("%.2f,%g\n" % (t, 1.5 if 400 <= k < 600 else 1.0))
PY
"$WAP" compare "$tmp/pc_run.csv" "$tmp/pc_ref.csv" --pieces 4,6 --json > "$tmp/pc.json"; check "compare --pieces exit 0" $?
python3 -c "import json,sys; p=json.load(open('$tmp/pc.json'))['pieces']; sys.exit(0 if len(p)==3 and abs(p[1]['CM']['share']-1)<1e-12 and abs(p[1]['CM']['rel_rms_diff']-0.5)<1e-12 and p[0]['CM']['share']==0 and p[1]['samples']==200 else 1)"
check "compare --pieces: the difference's share lies in the piece where the run departs" $?
bad "edges must increase" compare "$tmp/pc_run.csv" "$tmp/pc_ref.csv" --pieces 6,4
# wap compare --pitch: theta = 0.2 sin(w t) driven by exactly its moment satisfies the pitch
# equation; one 10 % stronger leaves a residual of 1/11 of its rms; a file is not a WAP run.
mkdir -p "$tmp/pr"
python3 - "$tmp/pr" <<'PY'
import json, math, sys
d = sys.argv[1]; I, K, w = 0.28, 3.0, 2 * math.pi * 0.3
json.dump({"I": I, "K": K, "damping": 0.0}, open(d + "/metrics.json", "w"))
with open(d + "/timeseries.csv", "w") as f, open(d + "/ref.csv", "w") as g:
    f.write("t,h,theta,thetadot,CT,CL,CM\n"); g.write("t,CM\n")
    for k in range(20001):
        t = 1e-3 * k; m = (K - I * w * w) * 0.2 * math.sin(w * t)
        f.write("%.4f,0,%.12g,%.12g,0,0,%.12g\n" % (t, 0.2 * math.sin(w * t), 0.2 * w * math.cos(w * t), m))
        if k % 10 == 0: g.write("%.3f,%.12g\n" % (t, 1.1 * m))
PY
"$WAP" compare "$tmp/pr" "$tmp/pr/ref.csv" --pitch --json > "$tmp/pr.json"; check "compare --pitch exit 0" $?
python3 -c "import json,sys; p=json.load(open('$tmp/pr.json'))['pitch']; sys.exit(0 if p['with_run_moment']['relative']<1e-4 and abs(p['with_reference_moment']['relative']-1/11)<1e-3 else 1)"
check "compare --pitch: exact moment leaves no residual, a 10 % stronger one 1/11" $?
bad "--pitch needs a WAP run directory" compare "$tmp/h.csv" "$ref" --pitch

# A generic run writes fields by default (t_end / 50 apart) and its ParaView view; wap render
# turns them into frames, a snapshot strip and a movie; wap paraview rewrites the view.
sed -e 's/^t_end = 150.0/t_end = 1.0/' -e 's/^average_from = 100.0/average_from = 0.0/' \
  -e 's/^dx = 0.05/dx = 0.1/' "$src/cases/validation/cylinder_re100.toml" > "$tmp/cyl.toml"
"$WAP" run "$tmp/cyl.toml" --out "$tmp/cyl" > /dev/null 2>&1; check "generic run exit 0" $?
n=$(ls "$tmp/cyl/fields" 2> /dev/null | wc -l)
[ "$n" -eq 51 ] && [ -f "$tmp/cyl/fields.pvd" ] && [ -f "$tmp/cyl/body.pvd" ]
check "generic run wrote 51 field files and both collections ($n)" $?
grep -q '^RANGE = 20$' "$tmp/cyl/view.py"; check "generic run wrote view.py (range 20)" $?
"$WAP" render "$tmp/cyl" --snapshots 3 --width 320 --height 180 > /dev/null 2>&1
check "render of a generic run exit 0" $?
[ "$(ls "$tmp/cyl/frames" | wc -l)" -eq 51 ] && [ -s "$tmp/cyl/snapshots.png" ] && [ -s "$tmp/cyl/movie.mp4" ]
check "render of a generic run: 51 frames, snapshots.png, movie.mp4" $?
"$WAP" paraview "$tmp/cyl" --range 50 > /dev/null && grep -q '^RANGE = 50$' "$tmp/cyl/view.py"
check "wap paraview --range 50 rewrites view.py" $?
bad "fields.pvd" paraview "$tmp"

"$WAP" --help > /dev/null; check "wap --help exit 0" $?
"$WAP" sea-state --help | grep -q "hs-wind"; check "sea-state --help lists --hs-wind" $?

if [ $fail -ne 0 ]; then echo "cli tests failed"; exit 1; fi
echo "cli tests passed"
