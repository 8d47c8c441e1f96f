#!/usr/bin/env bash
# End to end: a tiny study through `wap study run`, `wap render` and `wap report`, then the
# report's files; with --browser, the page in headless Chromium (images decoded, links
# resolve, videos have a duration) and a screenshot kept in $WAP_ARTEFACTS (or the study dir).
set -u
src=$1
browser=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if [ "$2" -eq 0 ]; then echo "ok   $1"; else echo "FAIL $1"; fail=1; fi; }

cat > "$tmp/tiny.toml" <<'TOML'
name = "tiny"
[study]
f_ratios = [3.0, 6.0]
realizations = [1, 2]
forcings = ["bimodal", "unimodal"]
dx = 0.06
t_end = 2.5
transient_periods = 0.0
ramp_time = 0.5
fields_every = 0.1
render_case = "SS2_bimodal_f6_R1"
[[sea_state]]
name = "SS2"
hs_wind = 1.5
TOML
"$WAP" study run "$tmp/tiny.toml" --out "$tmp/s" --jobs 2 > "$tmp/log" 2>&1
check "study run exit 0" $?
[ "$(wc -l < "$tmp/s/summary.csv")" -eq 9 ]; check "summary.csv has 8 cases" $?
[ "$(grep -c ',finished,' "$tmp/s/summary.csv")" -eq 8 ]; check "every case finished" $?
# --resume keeps finished cases: nothing reruns, so the runs' metrics stay untouched.
before=$(stat -c %Y "$tmp/s/runs/SS2_bimodal_f3_R1/metrics.json")
sleep 1
"$WAP" study run "$tmp/tiny.toml" --out "$tmp/s" --jobs 2 --resume > /dev/null 2>&1
[ "$(stat -c %Y "$tmp/s/runs/SS2_bimodal_f3_R1/metrics.json")" = "$before" ]; check "resume skips finished cases" $?
"$WAP" render "$tmp/s/runs/SS2_bimodal_f6_R1" --snapshots 6 --width 640 --height 360 > "$tmp/render.log" 2>&1
check "render exit 0" $?
probe=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=codec_name,nb_read_frames -of csv=p=0 "$tmp/s/runs/SS2_bimodal_f6_R1/movie.mp4")
frames=$(ls "$tmp/s/runs/SS2_bimodal_f6_R1/frames" | wc -l)
[ "$probe" = "h264,$frames" ]; check "movie is H.264 with one frame per field output ($probe, $frames frames)" $?
duration=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$tmp/s/runs/SS2_bimodal_f6_R1/movie.mp4")
python3 -c "import sys; sys.exit(0 if abs($duration - $frames / 30.0) < 0.1 else 1)"
check "movie lasts frames / 30 fps ($duration s)" $?
"$WAP" report "$tmp/s" > "$tmp/report.log" 2>&1
check "report exit 0" $?
index="$tmp/s/report/index.html"
for fig in ss_characterization signals_ss1a vorticity_ss1a_rep ss2_spectrum_Ct unimodal_vs_bimodal_f stw_ct stw_pitch_angle validation_stw_ct 'id="validation"' 'id="design"' 'id="facts"'; do
  grep -q "$fig" "$index"; check "report has $fig" $?
done
missing=0
for f in $(grep -o 'src="[^"]*"\|href="[^"]*"' "$index" | sed 's/^[a-z]*="//; s/"$//'); do
  [ -f "$tmp/s/report/$f" ] || { echo "  missing $f"; missing=1; }
done
[ $missing -eq 0 ]; check "every src/href of index.html resolves to a file" $?
grep -q 'http' "$index"; [ $? -ne 0 ]; check "no network references" $?
# Every figure also as SVG (XML with text elements) and PDF (fonts embedded, 7 in wide).
vec=0
for png in "$tmp"/s/report/*.png; do
  stem=${png%.png}
  [ -f "$stem.svg" ] && [ -f "$stem.pdf" ] || { echo "  no SVG/PDF beside $png"; vec=1; }
done
[ $vec -eq 0 ]; check "every figure has its SVG and PDF" $?
python3 - "$tmp"/s/report/*.svg <<'PY'
import sys, xml.etree.ElementTree as ET
ns = '{http://www.w3.org/2000/svg}'
for f in sys.argv[1:]:
    root = ET.parse(f).getroot()
    assert root.tag == ns + 'svg', f
    if 'snapshots_' not in f:
        assert len(root.findall('.//' + ns + 'text')) >= 5, f + ': too few text elements'
PY
check "every SVG parses as XML; charts have text elements for titles and ticks" $?
if command -v pdffonts > /dev/null; then
  bad=0
  for pdf in "$tmp"/s/report/*.pdf; do
    pdffonts "$pdf" | tail -n +3 | awk '$(NF-4) != "yes" { bad = 1 } END { exit bad }' || { echo "  fonts not embedded: $pdf"; bad=1; }
    pdfinfo "$pdf" | grep -q "^Page size: *504 x" || { echo "  not 7 in wide: $pdf"; bad=1; }
  done
  [ $bad -eq 0 ]; check "every PDF embeds its fonts and is 7 in wide" $?
fi

# One figure at a time (wap figure), the paper's two-panel ss2_spectrum_Ct at one column.
"$WAP" figure --list "$tmp/s" > "$tmp/list.txt" 2>&1
grep -q "^In .*ss2_spectrum_Ct" "$tmp/list.txt" && grep -q "signals_ss1a" "$tmp/list.txt"; check "figure --list names the study's figures" $?
"$WAP" figure ss2_spectrum_Ct "$tmp/s" --width 3.5in --font-size 8pt --out "$tmp/fig.pdf" > /dev/null 2>&1
check "figure ss2_spectrum_Ct as PDF exit 0" $?
if command -v pdfinfo > /dev/null; then
  pdfinfo "$tmp/fig.pdf" | grep -q "^Page size: *252 x"; check "the PDF is 3.5 in wide" $?
  pdffonts "$tmp/fig.pdf" | tail -n +3 | awk '$(NF-4) != "yes" { bad = 1 } END { exit bad || NR == 0 }'
  check "its fonts are embedded" $?
  pdftoppm -png -r 150 -singlefile "$tmp/fig.pdf" "$tmp/fig_pdf" && [ -s "$tmp/fig_pdf.png" ]
  check "pdftoppm renders it" $?
  cp "$tmp/fig_pdf.png" "${WAP_ARTEFACTS:-$tmp}/ss2_spectrum_Ct_3.5in.png" 2> /dev/null || true
fi
"$WAP" figure signals_ss1a "$tmp/s" --format svg --out "$tmp/sig.svg" > /dev/null 2>&1 &&
  python3 -c "import sys,xml.etree.ElementTree as E; r=E.parse(sys.argv[1]).getroot(); sys.exit(0 if r.get('width')=='252.00pt' and len(r.findall('.//{http://www.w3.org/2000/svg}text'))>=10 else 1)" "$tmp/sig.svg"
check "figure signals_ss1a as SVG: two panels' text at 3.5 in" $?
"$WAP" figure stw_ct "$tmp/s" --format png --dpi 200 --out "$tmp/stw.png" > /dev/null 2>&1 &&
  [ "$(head -c 8 "$tmp/stw.png" | od -An -c | tr -d ' ')" = "211PNG\r\n032\n" ]
check "figure stw_ct as PNG" $?
allfig=0
for name in $(sed -n 's/^In [^:]*: //p' "$tmp/list.txt"); do
  for fmt in svg pdf; do
    "$WAP" figure "$name" "$tmp/s" --format $fmt --out "$tmp/all_$name.$fmt" > /dev/null 2>&1 &&
      [ -s "$tmp/all_$name.$fmt" ] || { echo "  wap figure $name --format $fmt failed"; allfig=1; }
  done
done
[ $allfig -eq 0 ]; check "every figure of the study through wap figure as SVG and PDF" $?
"$WAP" figure nope "$tmp/s" > /dev/null 2>&1; [ $? -eq 2 ]; check "unknown figure: exit 2" $?
"$WAP" figure stw_ct "$tmp/s" --width 3.5inch > /dev/null 2>&1; [ $? -eq 2 ]; check "bad width: exit 2" $?
"$WAP" figure stw_ct "$tmp/s" --font-size 80pt > /dev/null 2>&1; [ $? -eq 2 ]; check "font size out of range: exit 2" $?
[ ! -e stw_ct.pdf ]; check "nothing written on bad input" $?

if [ "$browser" = "--browser" ]; then
  chrome=$(command -v chromium || command -v chromium-browser)
  if [ -z "$chrome" ]; then
    echo "FAIL browser test: chromium not installed"; fail=1
  else
    flags="--headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking --disable-component-update --disable-sync --user-data-dir=$tmp/chrome --allow-file-access-from-files"
    dom=$($chrome $flags --virtual-time-budget=15000 --run-all-compositor-stages-before-draw --dump-dom "file://$index" 2>/dev/null)
    echo "$dom" | grep -o 'data-wap-check="[^"]*"' | head -1
    echo "$dom" | grep -q 'data-wap-check="ok' ; check "browser: every image decoded, every video has a duration" $?
    art=${WAP_ARTEFACTS:-$tmp/s}
    mkdir -p "$art"
    $chrome $flags --window-size=1100,6000 --screenshot="$art/report_screenshot.png" "file://$index" > /dev/null 2>&1
    [ -s "$art/report_screenshot.png" ]; check "browser screenshot $art/report_screenshot.png" $?
  fi
fi
if [ $fail -ne 0 ]; then echo "report tests failed"; exit 1; fi
echo "report tests passed"
