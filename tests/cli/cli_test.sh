#!/usr/bin/env bash
# End-to-end tests of the spectrad command line: JSON keys (the contract), exit codes,
# and bad input (exit 2, a message naming file/line/field, nothing on stdout).
set -u
BIN="$1"
DATA="$2"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
pass=0
fail=0

ok() { pass=$((pass + 1)); }
bad() { fail=$((fail + 1)); echo "FAIL: $*"; }

# expect_json "description" "python expression over d" -- command...
expect_json() {
  local desc="$1" expr="$2"
  shift 3
  local out
  if ! out=$("$BIN" "$@" 2>"$TMP/err"); then bad "$desc: exit $? ($(cat "$TMP/err"))"; return; fi
  if python3 -c "import json,sys,math; d=json.loads(sys.stdin.read()); sys.exit(0 if ($expr) else 1)" <<<"$out"; then ok; else
    bad "$desc: $expr"; echo "$out" | head -20; fi
}

# expect_error "description" code "stderr substring" -- command...
expect_error() {
  local desc="$1" code="$2" needle="$3"
  shift 4
  "$BIN" "$@" >"$TMP/out" 2>"$TMP/err"
  local rc=$?
  if [ "$rc" -ne "$code" ]; then bad "$desc: exit $rc, expected $code ($(cat "$TMP/err"))"; return; fi
  if [ -s "$TMP/out" ]; then bad "$desc: wrote to stdout"; return; fi
  if ! grep -qF -- "$needle" "$TMP/err"; then bad "$desc: stderr lacks '$needle': $(cat "$TMP/err")"; return; fi
  ok
}

# --- color xyz -------------------------------------------------------------------
expect_json "xyz D65 emissive" 'set(["X","Y","Z","x","y"]) <= d.keys() and abs(d["x"]-0.31272)<2e-5 and abs(d["Y"]-100)<1e-9' -- color xyz --spectrum D65 --json
expect_json "xyz reflectance keys" 'set(["X","Y","Z","x","y","L","a","b","rgb_linear","srgb"]) <= d.keys() and len(d["srgb"])==3' -- color xyz --spectrum TCS01 --illuminant D65 --json
expect_json "xyz perfect white under D65 is L=100" 'abs(d["L"]-100)<1e-9 and abs(d["a"])<1e-9' -- color xyz --spectrum "$DATA/white.csv" --illuminant D65 --json
expect_json "xyz 1 nm perfect white under F11 is the white (one method for sample and white)" 'abs(d["Y"]-100)<1e-9 and abs(d["L"]-100)<1e-9 and abs(d["a"])<1e-9 and abs(d["b"])<1e-9 and d["method"]=="cie15-sum"' -- color xyz --spectrum "$DATA/white_1nm.csv" --illuminant F11 --json
# A file of several spectra: every one at once (color/batch.h). Greys of reflectance 1, 0.5 and
# 0.25 under D65: Y = 100, 50, 25 and L* = 116 (Y/100)^(1/3) - 16, a* = b* = 0 (CIE 15:2004 eq. 8.1).
python3 -c "
print('# spectrad-spectra 1'); print('# quantity: reflectance'); print('# unit: 1'); print('# source: cli test greys')
print('wavelength_nm,white,half,quarter')
for nm in range(360, 831, 5): print(f'{nm},1,0.5,0.25')" >"$TMP/xyz_greys.csv"
expect_json "xyz of a file of several spectra: each grey's Y and L*" "d['count']==3 and all(abs(r['Y']-100*k)<1e-9 and abs(r['L']-(116*k**(1/3)-16))<1e-9 and abs(r['a'])<1e-9 for r,k in zip(d['spectra'],(1,0.5,0.25)))" -- color xyz --spectrum "$TMP/xyz_greys.csv" --illuminant D65 --json
expect_json "xyz batch row equals the single spectrum (file#NAME)" "abs(d['X']-$("$BIN" color xyz --spectrum "$DATA/two.csv" --illuminant A --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["spectra"][1]["X"])'))<1e-10" -- color xyz --spectrum "$DATA/two.csv#b" --illuminant A --json
if [ "$("$BIN" color xyz --spectrum "$TMP/xyz_greys.csv" --illuminant D65 --csv | wc -l)" -eq 4 ]; then ok; else bad "xyz --csv: a header and one row per spectrum"; fi
expect_error "xyz batch of reflectances needs a light" 2 "need a light" -- color xyz --spectrum "$TMP/xyz_greys.csv"
# A declared reflectance below -0.05 is not noise: refused at its line and column (it gave
# L* = -31.6 without a word); a dark end's -0.003 is kept as measured.
python3 -c "
print('# spectrad-spectra 1'); print('# quantity: reflectance'); print('# unit: 1'); print('# source: cli test')
print('wavelength_nm,dark')
for nm in range(360, 831, 5): print(f'{nm},{-0.2 if nm == 550 else 0.01}')" >"$TMP/negative.csv"
expect_error "xyz: a reflectance of -0.2 is refused where it stands" 2 "negative.csv:44: field 'dark': a reflectance of -0.2 is impossible" -- color xyz --spectrum "$TMP/negative.csv" --illuminant D65 --json
sed 's/^550,-0.2$/550,-0.003/' "$TMP/negative.csv" >"$TMP/noise.csv"
expect_json "xyz: a reflectance's -0.003 of noise is kept" 'd["Y"] > 0' -- color xyz --spectrum "$TMP/noise.csv" --illuminant D65 --json
expect_error "xyz --csv is for several spectra" 2 "several spectra" -- color xyz --spectrum D65 --csv
expect_json "diverge: a 1 nm flat reflectance does not diverge" 'all(r["delta_e2000"]<1e-9 for r in d["rows"])' -- diverge --samples "$DATA/white_1nm.csv" --json
expect_json "xyz white -> srgb (1,1,1) through OCIO" 'all(abs(v-1)<1e-3 for v in d["srgb"])' -- color xyz --spectrum "$DATA/white.csv" --illuminant D65 --json
expect_error "xyz: a reflectance without a light says what to add" 2 "illuminant: 'TCS12' is a reflectance: its colour needs a light; add the illuminant" -- color xyz --spectrum TCS12 --json
expect_json "xyz: --as-light reads a reflectance as an emission" 'abs(d["Y"]-100)<1e-9 and d["mode"]=="emissive"' -- color xyz --spectrum TCS12 --as-light --json
expect_json "xyz 10 degree observer" 'abs(d["x"]-0.31381)<2e-5' -- color xyz --spectrum D65 --observer cie1964-10 --json
expect_json "xyz blackbody absolute luminance is finite and positive" 'd["Y"]>0 and "absolute" in d["normalisation"]' -- color xyz --spectrum blackbody:2856 --json
expect_json "xyz daylight generator" 'abs(d["x"]-0.3457)<2e-4' -- color xyz --spectrum D5003 --json

# --- color delta-e ----------------------------------------------------------------
expect_json "delta-e 2000 (Sharma pair 1)" 'abs(d["delta_e"]-2.0425)<5e-5' -- color delta-e --lab1 50,2.6772,-79.7751 --lab2 50,0,-82.7485 --json
expect_json "delta-e 76" 'abs(d["delta_e"]-13)<1e-12' -- color delta-e --lab1 50,1,2 --lab2 53,5,14 --formula 76 --json
expect_json "delta-e pairs" 'len(d["delta_e"])==2 and abs(d["delta_e"][1]-2.8615)<5e-5' -- color delta-e --pairs "$DATA/pairs.csv" --json
# SPECTRAD_SIMD caps the vector path: every path prints the same bits; a name that is no path is
# refused with exit 2, naming the variable.
default_pairs=$("$BIN" color delta-e --pairs "$DATA/pairs.csv" --json)
for path in portable avx2 avx512; do
  [ "$(SPECTRAD_SIMD=$path "$BIN" color delta-e --pairs "$DATA/pairs.csv" --json)" = "$default_pairs" ] && ok ||
    bad "SPECTRAD_SIMD=$path changed color delta-e's output"
done
SPECTRAD_SIMD=avx1024 expect_error "SPECTRAD_SIMD names no path" 2 "SPECTRAD_SIMD" -- color delta-e --pairs "$DATA/pairs.csv" --json

# --- instrument and peer files, --extrapolate (issue 17) ----------------------------
expect_error "a 380-730 nm measurement is refused, naming the option" 2 "(--extrapolate)" -- color xyz --spectrum "$DATA/instrument_380_730.txt#2" --illuminant D65 --json
expect_error "the refusal says what nearest does" 2 "7.2.2.1" -- color xyz --spectrum "$DATA/instrument_380_730.txt#2" --illuminant D65 --json
expect_json "nearest: a grey of 0.5 is Y = 50 at the white's chromaticity" "abs(d['Y']-50)<1e-9 and abs(d['x']-$("$BIN" color xyz --spectrum D65 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["x"])'))<1e-12" -- color xyz --spectrum "$DATA/instrument_380_730.txt#1" --illuminant D65 --extrapolate nearest --json
expect_json "nearest equals the end values written out" "abs(d['Y']-$("$BIN" color xyz --spectrum "$DATA/ramp_extended.csv" --illuminant D65 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["Y"])'))<1e-9" -- color xyz --spectrum "$DATA/instrument_380_730.txt#2" --illuminant D65 --extrapolate nearest --json
expect_json "nearest: the whole instrument file as a batch" 'len(d["spectra"])==2 and abs(d["spectra"][0]["Y"]-50)<1e-9' -- color xyz --spectrum "$DATA/instrument_380_730.txt" --illuminant D65 --extrapolate nearest --json
expect_error "--extrapolate takes error or nearest" 2 "nearest" -- color xyz --spectrum D65 --extrapolate clamp --json
expect_json "colour-science CSV layout" 'len(d["spectra"])==2 and abs(d["spectra"][0]["Y"]-25)<1e-9' -- color xyz --spectrum "$DATA/colour_science.csv" --illuminant D65 --json
expect_json "two-column .spd: an equal-energy light" 'd["spectrum"]=="flat" and abs(d["x"]-1/3)<2e-4 and abs(d["y"]-1/3)<2e-4' -- color xyz --spectrum "$DATA/flat.spd" --json
expect_error "a bad .spd names file, line and field" 2 "bad.spd:3: field 'value'" -- color xyz --spectrum "$DATA/bad.spd" --json
expect_json "cie2015-2 observer" 'd["observer"]=="cie2015-2" and abs(d["Y"]-100)<1e-9' -- color xyz --spectrum D65 --observer cie2015-2 --json
expect_json "CIE 15:2018 illuminant by name (published 0.3127, 0.3288)" 'abs(d["x"]-0.3127)<8e-5 and abs(d["y"]-0.3288)<8e-5' -- color xyz --spectrum FL3.15 --json
expect_json "FL10 is F10 from the CIE table (published 0.3458, 0.3588)" 'abs(d["x"]-0.3458)<5e-5 and abs(d["y"]-0.3588)<5e-5' -- color xyz --spectrum FL10 --json
expect_json "astm-e308: a 380-730 nm grey needs no extrapolation (E308 7.3) and stays grey" 'abs(d["Y"]-50)<1e-9 and d["method"]=="astm-e308"' -- color xyz --spectrum "$DATA/instrument_380_730.txt#1" --illuminant D65 --method astm-e308 --json
expect_json "astm-e308 --bandpass on the instrument batch" 'len(d["spectra"])==2 and abs(d["spectra"][0]["Y"]-50)<1e-9 and d["method"]=="astm-e308"' -- color xyz --spectrum "$DATA/instrument_380_730.txt" --illuminant D65 --method astm-e308 --bandpass --json
expect_error "--bandpass needs astm-e308" 2 "astm-e308" -- color xyz --spectrum "$DATA/instrument_380_730.txt#1" --illuminant D65 --bandpass --json
expect_error "an unknown method lists the four" 2 "astm-e308" -- color xyz --spectrum D65 --method simpson --json
expect_json "render with the CIE 2015 10 degree observer" 'd["observer"]=="cie2015-10" and d["counters"]=={"nan":0,"inf":0,"zero_pdf":0}' -- render --observer cie2015-10 --size 16x12 --spp 2 --quiet -o "$TMP/o2015.exr" --json
expect_error "render: --extrapolate takes error or nearest" 2 "nearest" -- render --extrapolate sideways --size 4x3 --spp 1 -o "$TMP/xe.exr" --json
# --- color cct / cri ----------------------------------------------------------------
expect_json "cct F11" 'abs(d["cct_K"]-4000)<10 and "duv" in d' -- color cct --spectrum F11 --json
expect_json "cct robertson A" 'abs(d["cct_K"]-2856)<2' -- color cct --spectrum A --method robertson1968 --json
expect_json "cct accepts its documented lower end, 1000 K (CODATA c2; the locus uses CIE c2 = 1.4388e-2)" 'abs(d["cct_K"]-1000*1.4388e-2/1.438776877e-2)<1e-3' -- color cct --spectrum blackbody:1000 --json
expect_error "cct below 1000 K is refused" 2 "1000 K" -- color cct --spectrum blackbody:980 --json
expect_json "cri F2" 'abs(d["Ra"]-64)<0.5 and len(d["R"])==14 and "cct_K" in d' -- color cri --spectrum F2 --json
# upsample: Smits 1999 Table 1 values (red basis 0.1012 in the first bin, 1.0149 above
# 618 nm); a grey round-trips to within the white basis' 8e-4.
expect_json "upsample red" 'len(d["bins"])==10 and abs(d["bins"][0]["reflectance"]-0.1012)<1e-9 and abs(d["bins"][7]["reflectance"]-1.0149)<1e-9 and d["round_trip"]["max_abs_error"]>0' -- color upsample --rgb 1,0,0 --json
expect_json "upsample grey" 'd["round_trip"]["max_abs_error"]<8e-4*0.5 and d["method"]=="smits1999"' -- color upsample --rgb 0.5,0.5,0.5 --json
expect_error "upsample negative" 2 "rgb: -0.1 is out of range: need >= 0" -- color upsample --rgb 0.5,-0.1,0.5 --json
# Jakob-Hanika: a grey is flat with c2 = u/sqrt(1-u^2), u = 2g-1 (g = 0.25: -0.57735).
expect_json "upsample jakob grey" 'abs(d["coefficients"][2]+0.5773502692)<1e-6 and abs(d["coefficients"][0])<1e-6 and d["round_trip"]["max_abs_error"]<1e-8' -- color upsample --rgb 0.25,0.25,0.25 --method jakob-hanika2019 --json
expect_json "upsample jakob colour" 'd["round_trip"]["max_abs_error"]<1e-4 and len(d["bins"])==48' -- color upsample --rgb 0.8,0.4,0.1 --method jakob-hanika2019 --json
expect_error "upsample jakob > 1" 2 "[0, 1]" -- color upsample --rgb 1.2,0.4,0.1 --method jakob-hanika2019 --json
expect_error "upsample method" 2 "smits1999" -- color upsample --rgb 0.5,0.1,0.5 --method jakob --json

# --- diverge ------------------------------------------------------------------------
expect_json "diverge default" 'len(d["rows"])==70 and set(["sample","illuminant","delta_e2000","srgb_spectral","srgb_rgb"]) <= d["rows"][0].keys() and set(d["by_illuminant"].keys())=={"D65","A","F2","F7","F11"} and d["by_illuminant"]["D65"]["max"]<1e-9 and d["by_illuminant"]["A"]["mean"]>0.5' -- diverge --json
expect_json "diverge subset acescg" 'len(d["rows"])==2 and d["space"]=="acescg"' -- diverge --illuminant F11 --samples TCS09 TCS12 --space acescg --json
expect_json "diverge file of samples" 'len(d["rows"])==2' -- diverge --illuminant A --samples "$DATA/two.csv" --json
expect_error "diverge --image: a missing image names the field and the file" 2 "image: '$TMP/no-cube.exr' no such file" -- diverge --image "$TMP/no-cube.exr" --json
expect_error "diverge --output without --image" 2 "output: is for image" -- diverge --output "$TMP/maps.exr" --json

# --- radiometry / optics -------------------------------------------------------------
expect_json "solid angle cone" 'abs(d["solid_angle_sr"]-2*math.pi*(1-math.cos(math.radians(30))))<1e-12' -- radiometry solid-angle --cone-half-angle-deg 30 --json
expect_json "solid angle octant with check" 'abs(d["solid_angle_sr"]-math.pi/2)<1e-12 and abs(d["numeric_sr"]-math.pi/2)<=d["numeric_error"]+1e-12' -- radiometry solid-angle --triangle 1,0,0,0,1,0,0,0,1 --check --grid 100 --json
expect_json "solid angle disk on axis" 'abs(d["solid_angle_sr"]-2*math.pi*(1-2/math.sqrt(5)))<1e-12' -- radiometry solid-angle --disk 0,0,2,0,0,-1,1 --json
expect_json "irradiance point" 'abs(d["irradiance_W_m2"]-2.5)<1e-12' -- radiometry irradiance --source point --position 0,0,2 --intensity 10 --json
expect_json "irradiance disk on axis" 'abs(d["irradiance_W_m2"]-math.pi*3*0.25/(0.25+1))<1e-12' -- radiometry irradiance --source disk --position 0,0,1 --source-normal 0,0,-1 --radius 0.5 --radiance 3 --json
expect_json "irradiance sphere" 'abs(d["irradiance_W_m2"]-math.pi*2/9)<1e-12' -- radiometry irradiance --source sphere --position 0,0,3 --radius 1 --radiance 2 --json
expect_json "irradiance polygon" 'd["irradiance_W_m2"]>0' -- radiometry irradiance --source polygon --vertices 1,-1,-1,1,1,-1,1,1,1,1,-1,1 --normal 1,0,0 --radiance 1 --json
expect_json "irradiance directional" 'abs(d["irradiance_W_m2"]-100/math.sqrt(2))<1e-9' -- radiometry irradiance --source directional --direction 1,0,1 --irradiance 100 --json
expect_json "blackbody keys" 'set(["exitance_W_m2","peak_nm","luminous_efficacy_lm_W","x","y"]) <= d.keys() and abs(d["exitance_W_m2"]-5.670374419e-8*5772**4)/d["exitance_W_m2"]<1e-9' -- radiometry blackbody --temperature-K 5772 --json
expect_json "fresnel glass normal" 'abs(d["R"]-0.04)<1e-12 and abs(d["R"]+d["T"]-1)<1e-15 and "R_schlick" in d' -- optics fresnel --ior 1.5 --angle-deg 0 --json
expect_json "fresnel BK7 keys" 'set(["R_s","R_p","R","T"]) <= d.keys()' -- optics fresnel --material BK7 --angle-deg 45 --json
expect_json "fresnel conductor" 'abs(d["R"]-(0.64+9)/(1.44+9))<1e-12' -- optics fresnel --ior 0.2,3 --angle-deg 0 --json
expect_json "fresnel gold is a conductor" 'd["ior"][1]>1 and 0.8<d["R"]<0.95 and "R_schlick" not in d' -- optics fresnel --material Au --wavelength-nm 620 --angle-deg 0 --json
expect_error "metal outside its model range" 2 "outside the model" -- optics fresnel --material Au --wavelength-nm 100 --angle-deg 10 --json
# A metal's n, k in a BRDF: the Lorentz-Drude model over its whole fit (Au 248-6200 nm), never held
# at its 830 nm value; beyond the fit, exit 2 naming the range (issue 27).
f2000=$("$BIN" brdf eval --model conductor --metal Au --alpha 0.2 --wi 0,0 --wo 0,0 --wavelength-nm 2000 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["f"])')
f830=$("$BIN" brdf eval --model conductor --metal Au --alpha 0.2 --wi 0,0 --wo 0,0 --wavelength-nm 830 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["f"])')
if python3 -c "import sys; sys.exit(0 if $f2000 > 1.015 * $f830 else 1)"; then ok; else bad "gold at 2000 nm is not its 830 nm value ($f2000 vs $f830)"; fi
expect_error "a metal's BRDF beyond its fit" 2 "[250, 6200] nm" -- brdf eval --model conductor --metal Au --alpha 0.2 --wi 0,0 --wo 0,0 --wavelength-nm 7000
# A grey BRDF's text output is one line for all its wavelengths; a coloured one, a line each.
if [ "$("$BIN" brdf eval --model lambert --albedo 0.5 --wi 30,0 --wo 20,180 | wc -l)" -eq 1 ] &&
   "$BIN" brdf eval --model lambert --albedo 0.5 --wi 30,0 --wo 20,180 | grep -qF "400-700 nm (16 wavelengths): f = 0.15915494 1/sr" &&
   [ "$("$BIN" brdf eval --model lambert --albedo TCS09 --wi 30,0 --wo 20,180 | wc -l)" -eq 16 ]; then ok; else
  bad "brdf eval: a grey BRDF in one line, a coloured one per wavelength"; fi
# The deprecation rule (CHANGELOG.md): --sigma, renamed --sigma-deg, still works and warns.
if [ "$("$BIN" brdf albedo --model oren-nayar --albedo 0.8 --sigma 20 --theta-o-deg 30 --json 2>"$TMP/warn")" = \
     "$("$BIN" brdf albedo --model oren-nayar --albedo 0.8 --sigma-deg 20 --theta-o-deg 30 --json)" ] &&
   grep -qF -- "--sigma is deprecated: use --sigma-deg (removed in 0.3.0)" "$TMP/warn"; then ok; else
  bad "--sigma: the deprecated alias of --sigma-deg ($(cat "$TMP/warn"))"; fi
expect_json "light list: the registry's light types" '[t["name"] for t in d["terms"]]==["point","spot","directional","environment"]' -- light list --json
expect_json "list: every vocabulary, each with terms" 'len(d)>=20 and all(v["terms"] for v in d)' -- list --json
expect_error "list: an unknown vocabulary lists the choices" 2 "choose one of brdf, light" -- list nope
expect_json "refract" 'd["tir"]==False and abs(d["angle_out_deg"]-math.degrees(math.asin(math.sin(math.radians(30))/1.5)))<1e-10' -- optics refract --ior-in 1 --ior-out 1.5 --angle-deg 30 --json
expect_json "refract TIR" 'd["tir"]==True and "angle_out_deg" not in d' -- optics refract --ior-in 1.5 --ior-out 1 --angle-deg 45 --json
# Vector optics against closed forms written here: the mirror r = d - 2 (d.n) n, the lecture's
# R = 2 (N.V) N - V, Snell's law (tangential components scale by n1 / n2, the refracted vector
# is a unit vector below the surface) and the Fresnel amplitudes r_s, r_p (Born & Wolf 1.5.2).
expect_json "reflect a travelling ray" 'max(abs(a-b) for a,b in zip(d["reflected"],[2**-0.5,0,2**-0.5]))<1e-15 and abs(d["angle_of_incidence_deg"]-45)<1e-12 and d["normal_flipped"]==False' -- optics reflect --direction 1,0,-1 --normal 0,0,1 --json
expect_json "reflect the lecture's view vector" 'max(abs(a-b) for a,b in zip(d["reflected"],[0,-2**-0.5,2**-0.5]))<1e-15' -- optics reflect --view 0,1,1 --json
expect_json "reflect: the normal turned to face the light" 'd["normal_flipped"]==True and d["normal"]==[0,0,1] and max(abs(a-b) for a,b in zip(d["reflected"],[0.6,0,0.8]))<1e-15' -- optics reflect --direction 3,0,-4 --normal 0,0,-2 --json
expect_json "reflect with Fresnel" 'abs(d["R"]-0.5*(((math.cos(math.radians(45))-1.5*math.sqrt(1-(math.sin(math.radians(45))/1.5)**2))/(math.cos(math.radians(45))+1.5*math.sqrt(1-(math.sin(math.radians(45))/1.5)**2)))**2+((1.5*math.cos(math.radians(45))-math.sqrt(1-(math.sin(math.radians(45))/1.5)**2))/(1.5*math.cos(math.radians(45))+math.sqrt(1-(math.sin(math.radians(45))/1.5)**2)))**2))<1e-12' -- optics reflect --direction 1,0,-1 --ior-in 1 --ior-out 1.5 --json
python3 - "$BIN" <<'PY' && ok || bad "refract: Snell's vector form on tilted geometry"
import json, math, subprocess, sys
# A tilted interface: n = (1, 2, 2) / 3, d at 50 deg from -n, glass 1.33 -> 1.7.
n = [1/3, 2/3, 2/3]; t1 = [2/3, -2/3, 1/3]  # t1 . n = 0, unit
th = math.radians(50); n1, n2 = 1.33, 1.7
d = [math.sin(th)*a - math.cos(th)*b for a, b in zip(t1, n)]
out = json.loads(subprocess.run([sys.argv[1], "optics", "refract", "--ior-in", str(n1), "--ior-out", str(n2),
    "--direction", ",".join(repr(x) for x in d), "--normal", ",".join(repr(x) for x in n), "--json"],
    check=True, capture_output=True, text=True).stdout)
t = out["refracted"]; dot = lambda a, b: sum(x*y for x, y in zip(a, b))
st = n1 / n2 * math.sin(th)
want = [st*a - math.sqrt(1 - st*st)*b for a, b in zip(t1, n)]
assert max(abs(a - b) for a, b in zip(t, want)) < 1e-14, (t, want)
assert abs(dot(t, t) - 1) < 1e-14 and dot(t, n) < 0
assert abs(out["angle_out_deg"] - math.degrees(math.asin(st))) < 1e-10
ci, ct = math.cos(th), math.sqrt(1 - st*st)
rs = (n1*ci - n2*ct) / (n1*ci + n2*ct); rp = (n2*ci - n1*ct) / (n2*ci + n1*ct)
assert abs(out["R_s"] - rs*rs) < 1e-14 and abs(out["R_p"] - rp*rp) < 1e-14 and abs(out["R"] + out["T"] - 1) < 1e-15
r = out["reflected"]; want_r = [a - 2*dot(d, n)*b for a, b in zip(d, n)]
assert max(abs(a - b) for a, b in zip(r, want_r)) < 1e-14
PY
expect_json "refract vector TIR" 'd["tir"]==True and d["refracted"] is None and d["R"]==1 and d["T"]==0 and max(abs(a-b) for a,b in zip(d["reflected"],[math.sin(math.radians(60)),0,0.5]))<1e-15' -- optics refract --ior-in 1.5 --ior-out 1 --angle-deg 60 --json
expect_error "reflect: a zero direction" 2 "non-zero" -- optics reflect --direction 0,0,0 --json
expect_error "reflect: both forms" 2 "exactly one" -- optics reflect --direction 1,0,-1 --view 0,0,1 --json
expect_error "refract: a direction and an angle" 2 "exactly one" -- optics refract --ior-in 1 --ior-out 1.5 --angle-deg 30 --direction 1,0,-1 --json
expect_error "refract: a negative index" 2 "--ior-in: -1 is out of range: need > 0" -- optics refract --ior-in -1 --ior-out 1.5 --angle-deg 30 --json
expect_error "negative radius" 2 "radius" -- radiometry solid-angle --disk 0,0,1,0,0,-1,-1 --json
expect_error "angle beyond 90 (|cos| > 1)" 2 "--angle-deg" -- optics fresnel --ior 1.5 --angle-deg 120 --json
expect_error "point source behind" 2 "behind" -- radiometry irradiance --source point --position 0,0,-2 --intensity 10 --json
expect_error "sphere behind" 2 "behind" -- radiometry irradiance --source sphere --position 0,0,-3 --radius 1 --radiance 1 --json
expect_error "unknown material" 2 "choose one of Ag | Au | Cu | Al | N-BK7" -- optics fresnel --material unobtainium --angle-deg 10 --json
expect_error "wavelength outside the table" 2 "outside the published range" -- optics fresnel --material BK7 --wavelength-nm 200 --angle-deg 10 --json
expect_error "bad vector" 2 "--point" -- radiometry solid-angle --cone-half-angle-deg 10 --point 1,2 --json
expect_error "two shapes" 2 "exactly one" -- radiometry solid-angle --cone-half-angle-deg 10 --disk 0,0,1,0,0,1,1 --json
expect_error "missing radiance" 2 "--radiance" -- radiometry irradiance --source sphere --position 0,0,3 --radius 1 --json
expect_error "blackbody T <= 0" 2 "temperature" -- radiometry blackbody --temperature-K -5 --json
# Photons against E = h c / lambda with the exact SI constants written here (h, c, e, N_A).
H=6.62607015e-34; C=299792458; E=1.602176634e-19; NA=6.02214076e23
expect_json "photon energy at 500 nm" "abs(d['photon_energy_J']-$H*$C/500e-9)<1e-30 and abs(d['photon_energy_eV']-$H*$C/500e-9/$E)<1e-14 and abs(d['frequency_THz']-$C/500e-9*1e-12)<1e-9" -- radiometry photons --wavelength-nm 500 --json
expect_json "photon rate of a 5 mW green laser" "abs(d['photons_per_s']/(0.005*532e-9/($H*$C))-1)<1e-14 and abs(d['micromol_photons_per_s']/(0.005*532e-9/($H*$C)/$NA*1e6)-1)<1e-14" -- radiometry photons --wavelength-nm 532 --power-W 0.005 --json
# A flat SPD scaled to 1 W over 400-700 nm: integral (1/300 W/nm) lambda / (h c) d lambda = (700^2 - 400^2) / 2 / 300 nm * 1e-9 / (h c).
expect_json "photon rate of a flat spectrum" "abs(d['power_W']-1)<1e-12 and abs(d['photons_per_s']/((700**2-400**2)/2/300*1e-9/($H*$C))-1)<1e-12 and abs(d['mean_photon_energy_eV']-1/d['photons_per_s']/$E)<1e-12 and all(abs(r['photons_per_s_per_nm']-r['W_per_nm']*r['wavelength_nm']*1e-9/($H*$C))<=1e-12*r['photons_per_s_per_nm'] for r in d['per_nm']) and len(d['per_nm'])==301" -- radiometry photons --spectrum "$DATA/white_1nm.csv" --power-W 1 --range-nm 400,700 --json
expect_error "photons: an analytic spectrum needs a band" 2 "--range-nm" -- radiometry photons --spectrum blackbody:3000 --json
expect_error "photons: a wavelength and a spectrum" 2 "exactly one" -- radiometry photons --wavelength-nm 500 --spectrum D65 --json
expect_error "photons: a negative wavelength" 2 "wavelength" -- radiometry photons --wavelength-nm -5 --json

# --- radiometry flux: closed forms re-derived here (Howell's catalogue), the quadratures against them
expect_json "flux: point onto a coaxial disk is I times its solid angle" "d['method']=='closed-form' and abs(d['flux_W']-10*2*math.pi*(1-2/math.sqrt(4+0.25)))<1e-12 and abs(d['fraction_of_source']-(1-2/math.sqrt(4.25))/2)<1e-14 and all(c['agrees'] and abs(c['difference_W'])<1e-8 for c in d['checks']) and len(d['checks'])==3" -- radiometry flux --source point --position 0,0,2 --intensity 10 --detector disk --detector-radius 0.5 --check --json
F41='(lambda R1,R2: (lambda X: (X-math.sqrt(X*X-4*(R2/R1)**2))/2)(1+(1+R2*R2)/(R1*R1)))'
expect_json "flux: coaxial disks by Howell C-41" "d['method']=='closed-form' and 'C-41' in d['formula'] and abs(d['flux_W']-100*math.pi*math.pi*0.09*$F41(0.3/0.8,0.5/0.8))<1e-11 and abs(d['source_flux_W']-100*math.pi*math.pi*0.09)<1e-11" -- radiometry flux --source disk --position 0,0,0 --source-normal 0,0,1 --radius 0.3 --radiance 100 --detector disk --detector-position 0,0,0.8 --detector-normal 0,0,-1 --detector-radius 0.5 --json
F11='(lambda X,Y: 2/(math.pi*X*Y)*(math.log(math.sqrt((1+X*X)*(1+Y*Y)/(1+X*X+Y*Y)))+X*math.sqrt(1+Y*Y)*math.atan(X/math.sqrt(1+Y*Y))+Y*math.sqrt(1+X*X)*math.atan(Y/math.sqrt(1+X*X))-X*math.atan(X)-Y*math.atan(Y)))'
expect_json "flux: facing rectangles by Howell C-11, and the quadrature agrees" "'C-11' in d['formula'] and abs(d['flux_W']-math.pi*2*$F11(2/0.5,1/0.5))<1e-12 and abs(d['mean_irradiance_W_m2']-d['flux_W']/2)<1e-14 and all(c['agrees'] for c in d['checks'])" -- radiometry flux --source polygon --vertices 0,0,0,2,0,0,2,1,0,0,1,0 --radiance 1 --detector rectangle --detector-position 1,0.5,0.5 --detector-normal 0,0,-1 --detector-size 2,1 --check --json
expect_json "flux: a tilted geometry without a closed form: the two quadratures agree" "d['method']=='irradiance-quadrature' and d['converged'] and d['error_estimate_W']<1e-9*d['flux_W'] and [c for c in d['checks'] if c['method']=='double-quadrature'][0]['agrees'] and not any(c['method']=='closed-form' for c in d['checks'])" -- radiometry flux --source disk --position 0,0,0 --source-normal 0.3,0,1 --radius 0.5 --radiance 1 --detector rectangle --detector-position 0.8,0.1,0.6 --detector-normal -0.6,0.1,-0.5 --detector-edge 0,1,0 --detector-size 0.7,1.4 --check --json
expect_json "flux: a directional beam on a tilted disk" "abs(d['flux_W']-500*math.pi*0.04*math.cos(math.radians(60)))<1e-10" -- radiometry flux --source directional --direction "$(python3 -c 'import math; print(f"{math.sin(math.radians(60))},0,{math.cos(math.radians(60))}")')" --irradiance 500 --detector disk --detector-radius 0.2 --json
expect_json "flux: a spectral source gives lumens at the blackbody's efficacy" "abs(d['flux_lm']/d['flux_W']-$("$BIN" radiometry blackbody --temperature-K 6500 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["luminous_efficacy_lm_W"])'))<1e-5*d['flux_lm']/d['flux_W'] and d['source']['emission']['unit']=='W/(m^2 sr)'" -- radiometry flux --source disk --position 0,0,0 --source-normal 0,0,1 --radius 0.1 --spectrum blackbody:6500 --range-nm 50,100000 --detector disk --detector-position 0,0,1 --detector-normal 0,0,-1 --detector-radius 0.1 --json
expect_json "flux: a Lambertian detector of albedo 0.4 reflects 0.4 of what it receives" "abs(d['reflected']['flux_W']-0.4*d['flux_W'])<=d['reflected']['error_estimate_W']+1e-12 and d['reflected']['error_estimate_W']<1e-6*d['flux_W'] and d['reflected']['converged']" -- radiometry flux --source sphere --position 0.2,0,1 --radius 0.3 --radiance 2 --detector disk --detector-radius 0.6 --detector-brdf lambert --albedo 0.4 --json
expect_json "flux: a mirror detector reflects its reflectance exactly (a delta albedo)" "abs(d['reflected']['flux_W']-0.8*d['flux_W'])<1e-14" -- radiometry flux --source point --position 0,0,1 --intensity 1 --detector disk --detector-radius 0.3 --detector-brdf mirror --reflectance 0.8 --json
expect_json "flux: a gold detector under D65 reflects a wavelength-dependent share" "0.3<d['reflected']['reflected_fraction']<0.95 and d['reflected']['wavelengths_nm']['count']==48 and d['reflected']['flux_lm']>0" -- radiometry flux --source point --position 0,0,1 --intensity 1 --spectrum D65 --detector disk --detector-radius 0.3 --detector-brdf conductor --alpha 0.3 --metal Au --json
expect_error "flux: a disk detector needs its radius" 2 "--detector-radius" -- radiometry flux --source point --position 0,0,1 --intensity 1 --detector disk --json
expect_error "flux: no closed form for this geometry" 2 "no closed form" -- radiometry flux --source disk --position 0,0,0 --source-normal 0.3,0,1 --radius 0.5 --radiance 1 --detector disk --detector-position 0,0,1 --detector-normal 0,0,-1 --detector-radius 0.2 --method closed-form --json
expect_error "flux: intensity does not apply to a disk" 2 "--intensity" -- radiometry flux --source disk --position 0,0,0 --source-normal 0,0,1 --radius 0.5 --intensity 1 --detector disk --detector-position 0,0,1 --detector-radius 0.2 --json
expect_error "flux: a detector through the sphere" 2 "passes through the sphere" -- radiometry flux --source sphere --position 0,0,0.1 --radius 0.3 --radiance 1 --detector disk --detector-radius 0.6 --json
expect_error "flux: a bent polygon detector" 2 "--detector-vertices" -- radiometry flux --source point --position 0,0,1 --intensity 1 --detector polygon --detector-vertices 0,0,0,1,0,0,1,1,0.3,0,1,0 --json
expect_error "flux: an anisotropic detector BRDF" 2 "isotropic" -- radiometry flux --source point --position 0,0,1 --intensity 1 --detector disk --detector-radius 0.3 --detector-brdf ward --rho-s 0.3 --alpha-x 0.1 --alpha-y 0.4 --json
expect_error "flux: model parameters without a model" 2 "--detector-brdf" -- radiometry flux --source point --position 0,0,1 --intensity 1 --detector disk --detector-radius 0.3 --albedo 0.5 --json

# --- spectrum show -------------------------------------------------------------------
# CIE 15:2004 Table T.1: D65 = 100 at 560 nm, 102.023 at 555, 98.1671 at 565 (here relative to 1).
expect_json "spectrum show: D65 against CIE 15 with its provenance" 'd["spectra"][0]["name"]=="D65" and (lambda v: v[560.0]==1 and abs(v[555.0]-1.02023)<1e-9 and abs(v[565.0]-0.981671)<1e-9)(dict(map(tuple,d["spectra"][0]["values"]))) and d["spectra"][0]["source"]!="" and d["spectra"][0]["tabulated"]' -- spectrum show D65 --json
expect_json "spectrum show: a reflectance says so" 'd["spectra"][0]["quantity"]=="reflectance" and len(d["spectra"][0]["values"])==95' -- spectrum show TCS12 --json
# Wien's displacement law: lambda_max = b / T, b = 2.897771955e-3 m K (CODATA 2018).
expect_json "spectrum show: a blackbody peaks where Wien says" 'abs(d["spectra"][0]["max"]["wavelength_nm"]-2.897771955e6/3000)<=0.1 and abs(d["spectra"][0]["max"]["value"]-1)<1e-15' -- spectrum show blackbody:3000 --range-nm 800,1100 --step-nm 0.1 --normalise --json
"$BIN" spectrum show D65 F11 "$DATA/white_1nm.csv" --plot "$TMP/sp.svg" --json >/dev/null &&
  python3 -c "
import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
lines = r.findall('{http://www.w3.org/2000/svg}polyline')
assert len(lines) == 3, len(lines)
assert len(lines[2].get('points').split()) == 471  # the 1 nm table's 360-830 nm
" "$TMP/sp.svg" && ok || bad "spectrum show --plot: an SVG with one line per spectrum"
"$BIN" spectrum show D65 F11 --plot "$TMP/spectra.png" --json >/dev/null && python3 - "$TMP/spectra.png" "$TMP/sp.svg" <<'PY' && ok || bad "spectrum show --plot: a PNG of the same plot, twice the SVG's size"
import re, struct, sys
b = open(sys.argv[1], "rb").read()
assert b[:8] == b"\x89PNG\r\n\x1a\n" and b[12:16] == b"IHDR"
w, h = struct.unpack(">II", b[16:24])
svg = open(sys.argv[2]).read()
W, H = (int(x) for x in re.search(r"width='(\d+)' height='(\d+)'", svg).groups())
assert (w, h) == (2 * W, 2 * H), (w, h, W, H)
PY
expect_error "spectrum show: the plot is SVG or PNG" 2 ".svg or .png" -- spectrum show D65 --plot "$TMP/x.pdf" --json
expect_json "spectrum show: a named metal is its normal-incidence reflectance" 'd["spectra"][0]["quantity"]=="reflectance" and "Rakic" in d["spectra"][0]["source"]' -- spectrum show Au --json
expect_error "spectrum show: an unknown spectrum" 2 "spectrum" -- spectrum show nosuchspectrum --json

# --- brdf ----------------------------------------------------------------------------
# --no-check: only the rule's own evaluations, n x 2n + n/2 x n + n/4 x n/2 = 672 for n = 16.
expect_json "brdf albedo --no-check counts the rule alone" 'd["evaluations"]==16*32+8*16+4*8 and d["error_is_bound"]==False and abs(d["albedo"]-0.5)<1e-12' -- brdf albedo --model lambert --albedo 0.5 --wavelength-nm 550 --gauss-n 16 --no-check --json
expect_json "brdf albedo lambert" 'abs(d["albedo"]-0.5)<=d["error_estimate"]+1e-12 and d["evaluations"]>0' -- brdf albedo --model lambert --albedo 0.5 --wavelength-nm 550 --json
expect_json "brdf albedo mc per wavelength" 'len(d["albedo"])==len(d["wavelengths_nm"])==16 and all(abs(a-0.5)<=e for a,e in zip(d["albedo"],d["error_estimate"]))' -- brdf albedo --model lambert --albedo 0.5 --method mc-cosine --samples 2000 --json
expect_json "brdf albedo phong normalized" 'abs(d["albedo"]-0.9)<=d["error_estimate"]' -- brdf albedo --model phong-normalized --kd 0.2 --ks 0.7 --exponent 100 --method qmc-sobol --wavelength-nm 550 --json
expect_json "brdf albedo lobe narrow phong" 'abs(d["albedo"]-1)<=d["error_estimate"]+1e-12' -- brdf albedo --model phong-normalized --kd 0 --ks 1 --exponent 10000 --method lobe --wavelength-nm 550 --json
expect_json "brdf albedo hemispherical lambert" 'abs(d["albedo"]-0.6)<=d["error_estimate"]+1e-12 and d["kind"]=="hemispherical-hemispherical"' -- brdf albedo --model lambert --albedo 0.6 --hemispherical --wavelength-nm 550 --json
expect_json "brdf eval" 'abs(d["f"]-0.5/math.pi)<1e-15' -- brdf eval --model lambert --albedo 0.5 --wi 10,0 --wo 40,90 --wavelength-nm 550 --json
expect_json "brdf check ggx" 'set(c["name"] for c in d["checks"])>={"chi2","weight_identity","reciprocity","energy","furnace"} and not d["unexpected_failures"]' -- brdf check --model ggx --alpha 0.3 --samples 50000 --json
expect_json "brdf check lecture phong reports its failures" '[c["passed"] for c in d["checks"] if c["name"]=="reciprocity"]==[False] and not d["unexpected_failures"]' -- brdf check --model phong-classic --ks 0.9 --exponent 1 --samples 50000 --json
"$BIN" brdf tabulate --model ggx --alpha 0.3 --format merl -o "$TMP/ggx.binary" >/dev/null && ok || bad "brdf tabulate"
ANALYTIC=$("$BIN" brdf albedo --model ggx --alpha 0.3 --wavelength-nm 550 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["albedo"])')
expect_json "brdf albedo of the tabulated file (within 5 % of the analytic model)" "abs(d['albedo']-$ANALYTIC)<0.05*$ANALYTIC and 'rgb_to_spectral' in d" -- brdf albedo --model "merl:$TMP/ggx.binary" --method mc-cosine --samples 20000 --wavelength-nm 550 --json
"$BIN" brdf tabulate --model ggx --alpha 0.3 --material Au --format table --resolution 24,24,25 -o "$TMP/au.sbrdf" >/dev/null && ok || bad "brdf tabulate table"
expect_json "brdf albedo of the spectral table is gold-coloured" 'd["albedo"][-1]>d["albedo"][0]+0.2' -- brdf albedo --model "table:$TMP/au.sbrdf" --method mc-brdf --samples 4000 --json
expect_error "brdf tabulate refuses to overwrite" 2 "--force" -- brdf tabulate --model lambert -o "$TMP/ggx.binary"
expect_error "brdf bad merl file" 2 "MERL" -- brdf albedo --model "merl:$DATA/pairs.csv" --json
NOFRESNEL=$("$BIN" brdf eval --model ggx --alpha 0.3 --wi 20,0 --wo 20,180 --wavelength-nm 550 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["f"])')
expect_json "brdf --fresnel none overrides the index" "d['f']==$NOFRESNEL" -- brdf eval --model ggx --alpha 0.3 --ior 1.5 --fresnel none --wi 20,0 --wo 20,180 --wavelength-nm 550 --json
expect_json "brdf dielectric Fresnel lowers the lobe" "d['f']<0.1*$NOFRESNEL" -- brdf eval --model ggx --alpha 0.3 --ior 1.5 --wi 20,0 --wo 20,180 --wavelength-nm 550 --json
expect_error "brdf conductor needs k" 2 "needs metal, or eta and k" -- brdf albedo --model ggx --alpha 0.3 --ior 1.5 --fresnel conductor --json
expect_error "brdf unknown model" 2 "unknown model" -- brdf albedo --model cook --json
expect_error "brdf bad method" 2 "--method" -- brdf albedo --model lambert --albedo 0.5 --method simpson --json
expect_error "brdf bad theta" 2 "theta" -- brdf eval --model lambert --albedo 0.5 --wi 95,0 --wo 10,0 --json
expect_error "brdf: a parameter the model does not have" 2 "is not a parameter of lambert" -- brdf eval --model lambert --albedo 0.5 --exponent 3 --wi 10,0 --wo 10,0 --json
expect_error "brdf: a required parameter" 2 "--exponent: is required" -- brdf eval --model phong-normalized --ks 0.5 --wi 10,0 --wo 10,0 --json
expect_error "brdf: both alpha and alpha_x" 2 "one of them" -- brdf eval --model ggx --alpha 0.3 --alpha-x 0.2 --wi 10,0 --wo 10,0 --json
expect_json "brdf: the scene's parameter names are the flags (ward rho_d, rho_s)" 'd["f"]>0' -- brdf eval --model ward --rho-d 0.3 --rho_s 0.2 --alpha 0.2 --wi 10,0 --wo 10,180 --wavelength-nm 550 --json
expect_error "brdf negative alpha" 2 "alpha" -- brdf albedo --model ggx --alpha -1 --json
R_AU=$("$BIN" optics fresnel --material Au --wavelength-nm 600 --angle-deg 0 --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["R"])')
expect_json "a named metal works where a spectrum does: Lambert of albedo Au is gold's normal-incidence Fresnel R" "abs(d['albedo']-$R_AU)<1e-9" -- brdf albedo --model lambert --albedo Au --wavelength-nm 600 --json
expect_json "brdf: the parameters used are echoed, defaults named" 'd["model_parameters"]=={"exponent":20,"kd":0,"ks":0.5} and d["defaulted_parameters"]==["kd"]' -- brdf albedo --model phong-classic --ks 0.5 --exponent 20 --wavelength-nm 550 --json

# --- shade -----------------------------------------------------------------------------
printf 'x,y,z,nx,ny,nz\n0,0,0,0,0,1\n2,0,0,0,0,-1\n' > "$TMP/v.csv"
expect_json "shade hand-computed" 'abs(d["colours"][0][3]-0.8)<1e-12 and abs(d["colours"][1][5]-0.1)<1e-12' -- shade "$TMP/v.csv" --light dir:0,0,1:1,1,1 --ambient 0.1,0.1,0.1 --diffuse 0.5,0.4,0.3 --specular 0.2,0.2,0.2 --shininess 10 --json
"$BIN" shade "$TMP/v.csv" --light pos:0,0,2:2,2,2:1,0,0.25 --diffuse 0.5,0.4,0.3 -o "$TMP/out.ply" >/dev/null && grep -q "property uchar red" "$TMP/out.ply" && ok || bad "shade ply output"
expect_json "shade spectral flat under D65 does not diverge" 'd["delta_e2000"]["max"]<1e-9 and len(d["per_vertex"])==2' -- shade "$TMP/v.csv" --spectral --light dir:0,0,1:D65 --ambient 0.1 --diffuse 0.5 --specular 0.2 --json
# --upsample: RGB material colours become spectra; the RGB model of a Jakob-Hanika spectrum
# is the input RGB to its round trip (< 1e-4 per term), so the facing vertex under D65 gives
# the hand-computed ambient + diffuse = (0.75, 0.4, 0.3); Smits' round trip is ~1e-2 off.
expect_json "shade upsample jakob-hanika" 'max(abs(a-b) for a,b in zip(d["per_vertex"][0]["rgb_rgb"],[0.75,0.4,0.3]))<2e-4' -- shade "$TMP/v.csv" --spectral --light dir:0,0,1:D65 --ambient 0.05,0.1,0.2 --diffuse 0.7,0.3,0.1 --upsample jakob-hanika2019 --json
expect_json "shade upsample smits" 'max(abs(a-b) for a,b in zip(d["per_vertex"][0]["rgb_rgb"],[0.75,0.4,0.3]))>5e-3' -- shade "$TMP/v.csv" --spectral --light dir:0,0,1:D65 --ambient 0.05,0.1,0.2 --diffuse 0.7,0.3,0.1 --upsample smits1999 --json
expect_error "shade RGB without --upsample" 2 "--upsample" -- shade "$TMP/v.csv" --spectral --light dir:0,0,1:D65 --diffuse 0.7,0.3,0.1 --json
expect_json "shade spectral red under F11 diverges" 'd["delta_e2000"]["max"]>1' -- shade "$TMP/v.csv" --spectral --light dir:0,0,1:F11*2 --diffuse TCS09 --json
expect_error "shade refuses to overwrite" 2 "--force" -- shade "$TMP/v.csv" -o "$TMP/out.ply"
printf 'x,y,z,nx,ny,nz\n0,0,0,0,0,0\n' > "$TMP/zero.csv"
expect_error "shade zero normal names the vertex" 2 "vertex 0" -- shade "$TMP/zero.csv" --json
# ... and its line: a comment, the header and four good vertices come first (line 7).
printf '# five vertices\nx,y,z,nx,ny,nz\n0,0,0,0,0,1\n1,0,0,0,0,1\n0,1,0,0,0,1\n1,1,0,0,0,1\n2,2,0,0,0,0\n' > "$TMP/zero5.csv"
expect_error "shade --hdr with an 8-bit encoding is refused, not written as floats" 2 "--hdr keeps values outside [0, 1]" -- shade "$TMP/v.csv" --hdr --encoding srgb8 -o "$TMP/hdr8.ply" --json
if [ ! -e "$TMP/hdr8.ply" ]; then ok; else bad "shade --hdr --encoding srgb8 wrote a file"; fi
expect_error "shade zero normal names its line" 2 "zero5.csv:7: field 'nx': vertex 4 has a zero normal" -- shade "$TMP/zero5.csv" --json
expect_error "shade bad light" 2 "--light" -- shade "$TMP/v.csv" --light spot:0,0,1:1,1,1 --json
# The homework's mesh: a UV sphere of 24 x 13 vertices (576 faces), twice, with usemtl names.
python3 - "$TMP/sph.obj" <<'PY'
import math, sys
out, base = [], 0
for name, cx in (("plastic", -1.1), ("gold", 1.1)):
    for j in range(13):
        for i in range(24):
            th, ph = math.pi * j / 12, 2 * math.pi * i / 24
            n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            out += ["v %.9f %.9f %.9f" % (cx + n[0], n[1], n[2]), "vn %.9f %.9f %.9f" % n]
    out.append("usemtl " + name)
    for j in range(12):
        for i in range(24):
            a, b = base + j * 24 + i + 1, base + j * 24 + (i + 1) % 24 + 1
            out += ["f %d//%d %d//%d %d//%d" % (a, a, a + 24, a + 24, b, b), "f %d//%d %d//%d %d//%d" % (b, b, a + 24, a + 24, b + 24, b + 24)]
    base += 312
open(sys.argv[1], "w").write("\n".join(out) + "\n")
PY
MATS=(--material "plastic:ambient=0.05,0.01,0.01;diffuse=0.6,0.1,0.1;specular=0.6;shininess=40" --material "gold:ambient=0.05,0.04,0.01;diffuse=0.35,0.25,0.05;specular=0.9;shininess=40;highlight=surface")
expect_json "shade: an OBJ's faces reach the PLY, sRGB-encoded as stated" 'd["faces"]==1152 and d["written"]["faces"]==1152 and d["written"]["encoding"]=="srgb8" and [m["vertices"] for m in d["per_material"]]==[0,312,312]' -- shade "$TMP/sph.obj" --light dir:1,1,1:1,1,1 "${MATS[@]}" -o "$TMP/sph.ply" --json
python3 - "$TMP/sph.ply" "$BIN" "$TMP/sph.obj" <<'PY' && ok || bad "shade: PLY faces and sRGB values"
import json, subprocess, sys
lines = open(sys.argv[1]).read().split("\n")
assert "element face 1152" in lines and "comment colour encoding: sRGB-encoded 8-bit (IEC 61966-2-1 transfer function), linear values clamped to [0, 1]" in lines
body = lines[lines.index("end_header") + 1:]
faces = [l for l in body if l.startswith("3 ")]
assert len(faces) == 1152 and all(0 <= int(i) < 624 for f in faces for i in f.split()[1:])
d = json.loads(subprocess.run([sys.argv[2], "shade", sys.argv[3], "--light", "dir:1,1,1:1,1,1", "--material", "plastic:ambient=0.05,0.01,0.01;diffuse=0.6,0.1,0.1;specular=0.6;shininess=40", "--material", "gold:ambient=0.05,0.04,0.01;diffuse=0.35,0.25,0.05;specular=0.9;shininess=40;highlight=surface", "--json"], capture_output=True, text=True, check=True).stdout)
enc = lambda x: round(255 * (12.92 * x if x <= 0.0031308 else 1.055 * x ** (1 / 2.4) - 0.055))
for k in (0, 100, 400):
    got = [int(v) for v in body[k].split()[3:6]]
    assert got == [enc(min(max(c, 0), 1)) for c in d["colours"][k][3:6]], (k, got)
PY
expect_json "shade: metal highlights take the surface colour, plastic ones the light's" 'd["per_material"][1]["brightest_rgb"][1]==d["per_material"][1]["brightest_rgb"][2] and d["per_material"][1]["brightest_rgb"][1]>0.3 and d["per_material"][2]["brightest_rgb"][0]>d["per_material"][2]["brightest_rgb"][1]>d["per_material"][2]["brightest_rgb"][2] and abs(d["parameters"]["materials"][2]["specular_term"][2]-0.9*0.05/0.35)<1e-12' -- shade "$TMP/sph.obj" --light dir:1,1,1:1,1,1 "${MATS[@]}" --json
"$BIN" shade "$TMP/sph.obj" --light dir:1,1,1:1,1,1 "${MATS[@]}" -o "$TMP/sph.png" --size 320,160 --interpolation phong >/dev/null && python3 - "$TMP/sph.png" <<'PY' && ok || bad "shade: a PNG picture of the mesh"
import struct, sys, zlib
b = open(sys.argv[1], "rb").read()
assert b[:8] == b"\x89PNG\r\n\x1a\n"
w, h, depth, kind = struct.unpack(">IIBB", b[16:26])
assert (w, h, depth, kind) == (320, 160, 8, 2) and b"sRGB" in b
# Decode the rows (filter bytes) and check the picture: background at the corner, the two
# spheres' centres lit, the left one red and the right one gold.
data, pos = b"", 8
while pos < len(b):
    n, t = struct.unpack(">I4s", b[pos:pos + 8]); data += b[pos + 8:pos + 8 + n] if t == b"IDAT" else b""; pos += 12 + n
raw, rows, prev = zlib.decompress(data), [], bytearray(w * 3)
for y in range(h):
    f, line = raw[y * (w * 3 + 1)], bytearray(raw[y * (w * 3 + 1) + 1:(y + 1) * (w * 3 + 1)])
    for i in range(len(line)):
        a = line[i - 3] if i >= 3 else 0; up = prev[i]; c = prev[i - 3] if i >= 3 else 0
        p = a + up - c; pr = a if abs(p - a) <= abs(p - up) and abs(p - a) <= abs(p - c) else (up if abs(p - up) <= abs(p - c) else c)
        line[i] = (line[i] + [0, a, up, (a + up) // 2, pr][f]) & 255
    rows.append(line); prev = line
px = lambda x, y: tuple(rows[y][3 * x:3 * x + 3])
assert px(0, 0) == (63, 63, 63)  # the default background, linear 0.05, sRGB-encoded
l, r = px(w // 4, h // 2), px(3 * w // 4, h // 2)
assert l[0] > 2 * l[1] and l[1] == l[2] and r[0] > r[1] > 2 * r[2], (l, r)
PY
expect_json "shade: a named metal as the spectral specular" 'd["parameters"]["materials"][0]["specular"]=="Au" and d["delta_e2000"]["max"]>=0' -- shade "$TMP/v.csv" --spectral --light dir:0,0,1:D65 --diffuse 0.1 --specular Au --shininess 20 --json
expect_json "shade: a named metal in the RGB variant, through the RGB model" 'd["parameters"]["materials"][0]["from_spectra"]["specular"]["spectrum"]=="Au" and d["parameters"]["materials"][0]["specular"][0]>d["parameters"]["materials"][0]["specular"][2]' -- shade "$TMP/v.csv" --light dir:0,0,1:1,1,1 --specular Au --json
expect_json "shade: every parameter is echoed, defaults included" 'd["parameters"]["materials"][0]=={"name":"default","ambient":[0,0,0],"diffuse":[0,0,0],"specular":[0,0,0],"shininess":1.0,"highlight":"light","specular_term":[0,0,0]} and d["parameters"]["view"]=="dir:0,0,1" and d["parameters"]["global_ambient"]=="1,1,1"' -- shade "$TMP/v.csv" --json
expect_error "shade: a picture needs faces" 2 "needs faces" -- shade "$TMP/v.csv" -o "$TMP/v.png" --json
expect_error "shade: an undefined usemtl" 2 "add --material gold" -- shade "$TMP/sph.obj" --material "plastic:diffuse=0.5" --json
expect_error "shade: an unknown material key" 2 "unknown key 'shine'" -- shade "$TMP/sph.obj" --material "plastic:shine=3" --json
expect_error "shade: an assignment beyond the mesh" 2 "the mesh has 2 vertices" -- shade "$TMP/v.csv" --material "m:diffuse=0.5" --assign m:0-5 --json
expect_error "shade: a metal without a colour" 2 "surface colour" -- shade "$TMP/v.csv" --highlight surface --specular 0.5 --json

# --- ocio-config --------------------------------------------------------------------
"$BIN" color ocio-config -o "$TMP/config.ocio" && grep -q "CIE-XYZ-D65" "$TMP/config.ocio" && ok || bad "ocio-config write"
expect_error "ocio-config refuses to overwrite" 2 "--force" -- color ocio-config -o "$TMP/config.ocio"
OCIO="$TMP/config.ocio" "$BIN" color xyz --spectrum TCS01 --illuminant D65 --json | grep -q "ocio:$TMP/config.ocio" && ok || bad "\$OCIO honoured"

# --- textures (docs/textures.md): a textured scene renders; a bad texture exits 2 naming the
# scene, the field and the image file, and writes nothing ------------------------------------
python3 - "$TMP" <<'PY'
import json, sys
t = sys.argv[1]
def scene(albedo):
    return {"camera": {"eye": [0, 0, 4], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 8, "height": 8},
            "materials": [{"name": "m", "type": "lambert", "albedo": albedo}],
            "shapes": [{"type": "quad", "corner": [-1, -1, 0], "edge_u": [2, 0, 0], "edge_v": [0, 2, 0], "material": "m"}],
            "lights": [{"type": "directional", "direction": [0, 0, -1], "irradiance": 1}]}
json.dump(scene({"uv_grid": 4}), open(f"{t}/tex_grid.json", "w"))
json.dump(scene({"texture": "missing.png"}), open(f"{t}/tex_missing.json", "w"))
open(f"{t}/notes.png", "w").write("not pixels\n")
json.dump(scene({"texture": "notes.png"}), open(f"{t}/tex_notimage.json", "w"))
PY
expect_json "render: a textured (UV grid) quad renders in both models" 'd["counters"]=={"nan":0,"inf":0,"zero_pdf":0} and d["per_material"][0]["material"]=="m"' -- render "$TMP/tex_grid.json" --spp 1 --quiet -o "$TMP/tex_grid.exr" --json
expect_error "render: a missing texture names the scene, the field and the file" 2 "tex_missing.json: field 'materials[0].albedo.texture': '$TMP/missing.png' no such file" -- render "$TMP/tex_missing.json" --spp 1 --quiet -o "$TMP/tex_missing.exr"
if [ ! -e "$TMP/tex_missing.exr" ]; then ok; else bad "render: a refused texture left an output"; fi
expect_error "render: a file that is not an image" 2 "cannot be read as an image" -- render "$TMP/tex_notimage.json" --spp 1 --quiet -o "$TMP/tex_notimage.exr"

# --- bad input: exit 2, message names file/line/field, nothing on stdout -----------------
expect_error "unknown spectrum" 2 "unknown spectrum 'F13'" -- color xyz --spectrum F13 --json
expect_error "unknown illuminant option named" 2 "--illuminant" -- color xyz --spectrum TCS01 --illuminant nope --json
expect_error "csv wavelengths out of order" 2 "out_of_order.csv:7: field 'wavelength_nm'" -- color xyz --spectrum "$DATA/out_of_order.csv" --json
expect_error "csv NaN" 2 "nan.csv:7: field 'refl'" -- color xyz --spectrum "$DATA/nan.csv" --json
expect_error "csv missing provenance" 2 "no_source.csv:1: field 'source'" -- color xyz --spectrum "$DATA/no_source.csv" --json
expect_error "cgats malformed" 2 "bad.sp:6: field 'SPEC_390'" -- color xyz --spectrum "$DATA/bad.sp" --json
expect_error "mismatched range" 2 "380-780" -- color xyz --spectrum "$DATA/short.csv" --illuminant D65 --json
expect_error "bad lab" 2 "--lab1" -- color delta-e --lab1 50,x,0 --lab2 50,0,0 --json
expect_error "bad pairs file" 2 "bad_pairs.csv:3: field 'b2'" -- color delta-e --pairs "$DATA/bad_pairs.csv" --json
expect_error "bad observer" 2 "observer" -- color xyz --spectrum D65 --observer cie2015 --json
expect_error "bad space" 2 "--space" -- diverge --space srgb --json
expect_error "missing required option" 2 "spectrum" -- color cct --json
expect_error "unknown subcommand" 2 "" -- frobnicate
expect_error "D-series out of range" 2 "4000" -- color cct --spectrum D3000 --json
expect_error "missing file" 2 "/nonexistent/x.csv: no such file" -- color xyz --spectrum /nonexistent/x.csv --json
OCIO=/nonexistent/config.ocio "$BIN" diverge --json >"$TMP/out" 2>"$TMP/err"; rc=$?
{ [ "$rc" -eq 2 ] && [ ! -s "$TMP/out" ] && grep -q "/nonexistent/config.ocio" "$TMP/err"; } && ok || bad "bad \$OCIO: rc $rc"

# --- render --shard and merge (docs/distributed.md) ----------------------------------------
# Exit 2 with the part and its field named, stdout empty, nothing written.
for k in 0 1 2; do "$BIN" render --size 12x9 --spp 16 --shard "$k/3" -o "$TMP/sh-$k.exr" --quiet >/dev/null || bad "shard $k"; done
expect_json "merge of three shards" 'd["merge"]["shards"]==3 and d["samples"]==12*9*16*2' -- merge "$TMP/sh-2.exr" "$TMP/sh-0.exr" "$TMP/sh-1.exr" -o "$TMP/sh.exr" --no-png --quiet --json
expect_error "merge: a missing shard is named" 2 "shard(s) 1 of 3 missing" -- merge "$TMP/sh-0.exr" "$TMP/sh-2.exr" -o "$TMP/sh-gap.exr" --no-png
expect_error "merge: a shard twice" 2 "shard 0/3 again" -- merge "$TMP/sh-0.exr" "$TMP/sh-0.exr" "$TMP/sh-1.exr" "$TMP/sh-2.exr" -o "$TMP/sh-twice.exr" --no-png
head -c 2000 "$TMP/sh-1.exr" >"$TMP/sh-cut.exr"
expect_error "merge: a part cut short names the file" 2 "sh-cut.exr" -- merge "$TMP/sh-0.exr" "$TMP/sh-cut.exr" "$TMP/sh-2.exr" -o "$TMP/sh-cut-out.exr" --no-png
expect_error "merge: not a part" 2 "spectrad.part.format" -- merge "$TMP/sh.exr" -o "$TMP/sh-notpart.exr" --no-png
if ls "$TMP"/sh-gap* "$TMP"/sh-twice* "$TMP"/sh-cut-out* "$TMP"/sh-notpart* >/dev/null 2>&1; then bad "a refused merge wrote a file"; else ok; fi
expect_error "render --shard: K beyond N" 2 "--shard" -- render --size 12x9 --spp 16 --shard 3/3 -o "$TMP/sh-bad.exr"
expect_error "render --pilot needs --target-noise" 2 "--target-noise" -- render --size 12x9 --spp 16 --pilot -o "$TMP/pl.exr"
"$BIN" sweep angle-deg=0:80:5 --shard 0/2 -- optics fresnel --ior 1.5 >"$TMP/sw-0.json" || bad "sweep shard"
expect_error "sweep --merge: a missing shard" 2 "shard(s) 1 of 2 missing" -- sweep --merge "$TMP/sw-0.json"
expect_error "sweep --merge: a missing file is named" 2 "no-such-sweep.json" -- sweep --merge "$TMP/no-such-sweep.json"

# --- render ----------------------------------------------------------------------------
# The default scene, small: the JSON summary's keys are the contract.
expect_json "render default scene summary keys" 'set(["mean","p95","max","frac_gt_1","frac_gt_2_3"]) <= d["delta_e2000"].keys() and len(d["outputs"])==5 and d["counters"]=={"nan":0,"inf":0,"zero_pdf":0} and "render" in d["timing_s"] and len(d["per_material"])>=18 and d["probes"][0]["object"]=="wall" and len(d["probes"][0]["radiance"]["values"])==95 and len(d["probes"][0]["rgb_rgb"])==3 and len(d["probes"][0]["XYZ"])==3' -- render --size 64x48 --spp 2 --quiet --probe 32,2 -o "$TMP/def.exr" --json
[ -s "$TMP/def.exr" ] && [ -s "$TMP/def-compare.png" ] && [ -s "$TMP/def-deltaE.png" ] && [ -s "$TMP/def-significant.png" ] && [ -s "$TMP/def-summary.json" ] && ok || bad "render outputs written"
# compare: the render's own layers give the render's own Delta E (same white); two seeds per
# side give noise and significance; errors name the file and field.
"$BIN" render --size 32x24 --spp 8 --quiet -o "$TMP/cmp1.exr" --json >"$TMP/cmp1.json" 2>/dev/null
"$BIN" render --size 32x24 --spp 8 --seed 2 --quiet -o "$TMP/cmp2.exr" --json >/dev/null 2>&1
CW=$(python3 -c "import json; print(','.join(repr(v) for v in json.load(open('$TMP/cmp1.json'))['white']['XYZ']))")
expect_json "compare XYZ vs rgbXYZ layers reproduces render's Delta E" "abs(d['delta_e2000']['mean']-$(python3 -c "import json; print(json.load(open('$TMP/cmp1.json'))['delta_e2000']['mean'])"))<1e-4 and len(d['per_region'])==16 and d['layer_a']=='XYZ'" -- compare "$TMP/cmp1.exr" "$TMP/cmp1.exr" --layer-a XYZ --layer-b rgbXYZ --white "$CW" -o "$TMP/cmpout.exr" --json
expect_json "compare with two renders per side: noise and significance" '"significance" in d and d["significance"]["pooled_window"]==5 and d["noise_delta_e2000"]["combined"]["mean"]>0 and len(d["outputs"])==4' -- compare "$TMP/cmp1.exr" "$TMP/cmp1.exr" --a2 "$TMP/cmp2.exr" --b2 "$TMP/cmp2.exr" --layer-a XYZ --layer-b rgbXYZ --regions 2x2 -o "$TMP/cmpsig.exr" --json
[ -s "$TMP/cmpsig-significant.png" ] && [ -s "$TMP/cmpsig-deltaE.png" ] && ok || bad "compare writes its maps"
expect_error "compare: an ambiguous EXR names its layers" 2 "rgbXYZ" -- compare "$TMP/cmp1.exr" "$TMP/cmp1.exr" -o "$TMP/cmpbad.exr"
expect_error "compare: a missing file is named" 2 "nope.exr" -- compare "$TMP/nope.exr" "$TMP/cmp1.exr" --layer-b XYZ -o "$TMP/cmpbad.exr"
expect_error "compare: --a2 needs --b2" 2 "--b2" -- compare "$TMP/cmp1.exr" "$TMP/cmp1.exr" --layer-a XYZ --layer-b XYZ --a2 "$TMP/cmp2.exr" -o "$TMP/cmpbad.exr"
expect_error "compare: bad --regions" 2 "--regions" -- compare "$TMP/cmp1.exr" "$TMP/cmp1.exr" --layer-a XYZ --layer-b XYZ --regions 0x3 -o "$TMP/cmpbad.exr"
[ ! -e "$TMP/cmpbad.exr" ] && ok || bad "a rejected compare left its output"
# Adaptive sampling: the summary's report, its limits, and its option errors.
expect_json "render --target-noise reports spp, the noise against the target and significance" 'd["spp"] is None and d["adaptive"]["spp"]["spectral"]["max"]<=256 and d["adaptive"]["spp"]["spectral"]["mean"]>=4 and "frac_above_target" in d["noise_delta_e2000"] and d["noise_delta_e2000"]["target"]==3 and d["significance"]["fdr_q"]==0.05 and all(len(r["delta_e2000_of_mean_ci95"])==2 for r in d["per_material"]) and d["adaptive"]["pixels_at_time_limit"]==0' -- render --size 32x24 --target-noise 3 --max-spp 256 --quiet -o "$TMP/ad.exr" --json
expect_error "render --target-noise must be positive" 2 "--target-noise" -- render --size 8x6 --target-noise -1 --quiet -o "$TMP/ad1.exr"
expect_error "render --max-spp needs adaptive sampling (not --spp)" 2 "--target-noise" -- render --size 8x6 --spp 4 --max-spp 64 --quiet -o "$TMP/ad2.exr"
expect_json "the default scene samples adaptively to its render.target_noise (1), bounded by --max-spp" 'd["spp"] is None and d["adaptive"]["target_noise"]==1 and d["adaptive"]["max_spp"]==32 and d["adaptive"]["spp"]["spectral"]["max"]<=32 and d["sampler"]=="sobol" and d["dispersion"]=="split"' -- render --size 16x12 --max-spp 32 --quiet -o "$TMP/ad6.exr" --json
expect_json "one model renders the scene's fixed spp" 'd["spp"]==64 and "adaptive" not in d' -- render --size 8x6 --mode spectral --quiet -o "$TMP/ad7.exr" --json
expect_error "render --target-noise excludes --spp" 2 "--spp" -- render --size 8x6 --target-noise 1 --spp 4 --quiet -o "$TMP/ad3.exr"
expect_error "render --target-noise needs both models" 2 "--mode both" -- render --size 8x6 --target-noise 1 --mode spectral --quiet -o "$TMP/ad4.exr"
expect_error "render --delta-e-scale must be positive" 2 "--delta-e-scale" -- render --size 8x6 --spp 2 --delta-e-scale -2 --quiet -o "$TMP/ad5.exr"
for f in ad1 ad2 ad3 ad4 ad5; do [ ! -e "$TMP/$f.exr" ] || bad "a rejected adaptive render left $f.exr"; done
expect_error "render refuses to replace outputs" 2 "--force" -- render --size 8x6 --spp 1 --quiet -o "$TMP/def.exr" --json
cat >"$TMP/plane.json" <<'EOF2'
{"camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 160, "height": 120},
 "materials": [{"name": "m", "type": "lambert", "albedo": 0.6}],
 "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
 "lights": [{"type": "point", "position": [0, 0, 2], "intensity": {"constant": 0.01}}]}
EOF2
# Probe at the image centre: the camera looks at the origin, so the ray hits (0,0,0): r = 2,
# cos = 1, L = 0.6/pi * 0.01 / 4 at every wavelength. The probe averages jittered rays over
# the pixel (0.02 m at this resolution), where L ~ 1/r^3 varies by < 1e-3.
expect_json "render probe matches rho/pi I cos/r^2" 'all(abs(v-0.6/math.pi*0.01/4)/(0.6/math.pi*0.01/4)<1e-3 for v in d["probes"][0]["radiance"]["values"])' -- render "$TMP/plane.json" --spp 16 --bounces 0 --quiet --probe 79,59 --probe 80,60 -o "$TMP/plane.exr" --json
expect_json "render --plan skips shadow rays for one plane" 'd["shadow_rays"]==False and any("shadow rays skipped" in n for n in d["plan"])' -- render "$TMP/plane.json" --plan --json
expect_json "render summary carries the plan" 'len(d["plan"])>=3' -- render "$TMP/plane.json" --spp 1 --quiet -o "$TMP/plan.exr" --json
expect_json "render spectral only" '"delta_e2000" not in d and len(d["outputs"])==3' -- render "$TMP/plane.json" --mode spectral --spp 1 --quiet -o "$TMP/sp.exr" --spectral-channels 10 --json
sed 's/"albedo": 0.6/"albedo": -1/' "$TMP/plane.json" >"$TMP/badm.json"
expect_error "render bad material names the JSON path" 2 "materials[0].albedo" -- render "$TMP/badm.json" -o "$TMP/x.exr" --json
printf '{"camera": {"eye": [0,0,0],, }}' >"$TMP/syntax.json"
expect_error "render JSON syntax error names the line" 2 "syntax.json:1" -- render "$TMP/syntax.json" -o "$TMP/y.exr" --json
expect_error "render probe outside the image" 2 "--probe" -- render "$TMP/plane.json" --probe 999,0 -o "$TMP/z.exr" --json
[ ! -e "$TMP/x.exr" ] && [ ! -e "$TMP/y.exr" ] && [ ! -e "$TMP/z.exr" ] && ok || bad "failed renders leave no output"
# Interrupted: SIGINT mid-render exits 130 and leaves no output file, not even a temporary.
mkdir -p "$TMP/int"
# The signal goes once the progress bar shows (the render has run a second), not after a
# fixed delay, which a loaded machine could spend before the handler is installed.
"$BIN" render --size 320x240 --spp 256 -o "$TMP/int/int.exr" >"$TMP/int.out" 2>"$TMP/int.err" &
pid=$!
for _ in $(seq 300); do grep -q "%" "$TMP/int.err" 2>/dev/null && break; sleep 0.1; done
kill -INT "$pid"
wait "$pid"
rc=$?
{ [ "$rc" -eq 130 ] && [ -z "$(ls -A "$TMP/int")" ] && grep -q "no output" "$TMP/int.err"; } && ok || bad "interrupted render: rc $rc, files: $(ls -A "$TMP/int")"
# Interrupted while writing: kill -TERM at times spread over the end of a render that
# replaces existing outputs. Every output must then be byte-identical to the previous run's
# or to a complete new run's (renders are deterministic), and no temporary may remain.
mkdir -p "$TMP/iw" "$TMP/iwnew"
"$BIN" render --size 160x120 --spp 2 --quiet -o "$TMP/iw/o.exr" >/dev/null 2>&1
t0=$(date +%s.%N)
"$BIN" render --size 160x120 --spp 6 --quiet -o "$TMP/iwnew/o.exr" >/dev/null 2>&1
t1=$(date +%s.%N)
old_sums=$(cd "$TMP/iw" && md5sum o.exr o-compare.png o-deltaE.png | cut -c1-32)
cp -r "$TMP/iw" "$TMP/iwold"
new_sums=$(cd "$TMP/iwnew" && md5sum o.exr o-compare.png o-deltaE.png | cut -c1-32)
iw_ok=1
for frac in 0.55 0.7 0.8 0.86 0.9 0.94 0.97 1.0; do
  d=$(python3 -c "print(max(0.05, ($t1 - $t0) * $frac))")
  rm -rf "$TMP/iw" && cp -r "$TMP/iwold" "$TMP/iw"  # the previous outputs, each time
  "$BIN" render --size 160x120 --spp 6 --quiet --force -o "$TMP/iw/o.exr" >/dev/null 2>"$TMP/iw.err" &
  pid=$!
  sleep "$d"
  kill -TERM "$pid" 2>/dev/null
  wait "$pid"
  for f in o.exr o-compare.png o-deltaE.png; do
    sum=$(md5sum "$TMP/iw/$f" | cut -c1-32)
    grep -qx "$sum" <<<"$old_sums"$'\n'"$new_sums" || { iw_ok=0; echo "interrupted write at ${d}s left a mixed or truncated $f"; }
  done
  [ "$(ls -A "$TMP/iw" | grep -c tmp)" -eq 0 ] || { iw_ok=0; echo "temporary left: $(ls -A "$TMP/iw")"; }
done
[ "$iw_ok" -eq 1 ] && ok || bad "interrupted writes"
# The scene schema (docs/scene.schema.json) accepts the shipped scenes and rejects bad ones;
# the example scenes also render.
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
PYJS=""
for p in python3 /usr/bin/python3; do if "$p" -c "import jsonschema" 2>/dev/null; then PYJS="$p"; break; fi; done
if [ -z "$PYJS" ]; then bad "no python3 with jsonschema (make deps installs python3-jsonschema)"; else
  "$PYJS" "$ROOT/tests/cli/validate_scene.py" "$ROOT/docs/scene.schema.json" "$ROOT/scenes/default.json" "$ROOT"/scenes/examples/*.json "$ROOT"/scenes/examples/fluorescence/*.json "$TMP/plane.json" && ok || bad "schema rejects a valid scene"
  printf '{"camera": {"eye": [0,0,0], "look_at": [0,1,0]}, "shapes": [], "lights": [{"type": "point", "position": [0,0,1], "intensity": {"spectrum": "A", "lines": [[546.07, 0.5]]}}]}' >"$TMP/s0.json"
  "$PYJS" "$ROOT/tests/cli/validate_scene.py" "$ROOT/docs/scene.schema.json" "$TMP/s0.json" && ok || bad "schema rejects a line emission"
  printf '{"camera": {"eye": [0,0,0], "look_at": [0,1,0]}, "materails": [], "shapes": []}' >"$TMP/s1.json"
  printf '{"camera": {"eye": [0,0,0], "look_at": [0,1,0]}, "shapes": [{"type": "sphere", "center": [0,0,0], "material": "m"}]}' >"$TMP/s2.json"
  printf '{"camera": {"eye": [0,0,0], "look_at": [0,1,0]}, "shapes": [], "lights": [{"type": "point", "position": [0,0,1], "intensity": {"spectrum": "A", "rgb": [1,1,1]}}]}' >"$TMP/s3.json"
  # A key of another model, and both alpha and alpha_x + alpha_y (the registry's alternatives).
  printf '{"camera": {"eye": [0,0,0], "look_at": [0,1,0]}, "materials": [{"type": "ggx", "alpha": 0.2, "kd": 0.5}], "shapes": []}' >"$TMP/s4.json"
  printf '{"camera": {"eye": [0,0,0], "look_at": [0,1,0]}, "materials": [{"type": "ward", "alpha": 0.2, "alpha_x": 0.1, "alpha_y": 0.1}], "shapes": []}' >"$TMP/s5.json"
  "$PYJS" "$ROOT/tests/cli/validate_scene.py" "$ROOT/docs/scene.schema.json" --invalid "$TMP/s1.json" "$TMP/s2.json" "$TMP/s3.json" "$TMP/s4.json" "$TMP/s5.json" && ok || bad "schema accepts an invalid scene"
fi
for f in "$ROOT"/scenes/examples/*.json; do
  expect_json "example $(basename "$f") renders" 'd["counters"]["nan"]==0 and d["delta_e2000"]["max"]>=0' -- render "$f" --size 40x30 --spp 2 --quiet -o "$TMP/ex-$(basename "$f" .json).exr" --json
done
# --- bench ----------------------------------------------------------------------------
# Under the sanitizers (`make test-sanitize` sets SPECTRAD_TEST_SANITIZED) the bench leaves out
# its render and sampler sections: they are renders, which the sanitized unit tests run, and
# they took 232 s of the instrumented cli test (165 and 67 s, measured). `make test` checks the
# whole contract.
if [ -n "${SPECTRAD_TEST_SANITIZED:-}" ]; then
  bench_only=(--only integrals --only kernels --only bvh --only embree --only textures --only fluorescence)
  bench_render='"render" not in d'
else
  bench_only=()
  bench_render='d["render"]["spectral8_over_rgb"]>0'
fi
expect_json "bench --quick JSON contract" 'all(set(["case","method","budget","time_s","error","error_estimate","evaluations"]) <= r.keys() for r in d["rows"]) and any(r["case"]=="ggx_a0.1_t60" for r in d["rows"]) and all(set(["name","per_s"]) <= k.keys() for k in d["kernels"]) and "bound_per_s" in d["kernels"][0] and all(len([r for r in d["simd"]["rows"] if r["isa"]==p])==5 for p in d["simd"]["peaks"]) and all(r["per_s"]>0 and r["bound_per_s"]>0 for r in d["simd"]["rows"]) and '"$bench_render"' and all(r["nodes"]>0 for r in d["bvh"]["rows"]) and len(d["outputs"]["plots"])>=6' -- bench --quick "${bench_only[@]}" -o "$TMP/bench" --json
[ -s "$TMP/bench/bench.csv" ] && grep -q "<svg" "$TMP/bench/ggx_a0.1_t60.svg" && ok || bad "bench outputs"
expect_error "bench unknown case" 2 "known: " -- bench --case ggx_a0.2_t60 -o "$TMP/bench2" --json
expect_error "bench refuses to replace outputs" 2 "--force" -- bench --quick --case lambert_t60 -o "$TMP/bench" --json
# --- bad input: every reader (docs/validation.md, "Bad input") -------------------------
mesh_scene() {  # a scene whose only shape is the mesh file $1
  printf '{"camera": {"eye": [0,-3,2], "look_at": [0,0,0], "width": 8, "height": 6},
 "materials": [{"name": "m", "type": "lambert", "albedo": 0.5}],
 "shapes": [{"type": "mesh", "file": "%s", "material": "m"}],
 "lights": [{"type": "point", "position": [0,0,2], "intensity": {"constant": 0.01}}]}' "$1"
}
printf 'v 0 0 0\nv 1 0 0\nf 1 2 9\n' >"$TMP/badidx.obj"
mesh_scene "$TMP/badidx.obj" >"$TMP/badobj.json"
expect_error "OBJ face index out of range names file and line" 2 "badidx.obj:3" -- render "$TMP/badobj.json" -o "$TMP/bo.exr" --json
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3%0150d\n' 0 >"$TMP/hugeidx.obj"
mesh_scene "$TMP/hugeidx.obj" >"$TMP/hugeidx.json"
expect_error "OBJ face index beyond any integer type (the fuzzer's find)" 2 "out of range" -- render "$TMP/hugeidx.json" -o "$TMP/hi.exr" --json
printf 'v 0 0 zz\n' >"$TMP/badnum.obj"
mesh_scene "$TMP/badnum.obj" >"$TMP/badnum.json"
expect_error "OBJ non-numeric coordinate" 2 "badnum.obj:1" -- render "$TMP/badnum.json" -o "$TMP/bn.exr" --json
printf 'ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0123456789' >"$TMP/trunc.ply"
mesh_scene "$TMP/trunc.ply" >"$TMP/trunc.json"
expect_error "PLY truncated binary body" 2 "trunc.ply" -- render "$TMP/trunc.json" -o "$TMP/tp.exr" --json
printf 'ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nend_header\n' >"$TMP/huge.ply"
mesh_scene "$TMP/huge.ply" >"$TMP/huge.json"
expect_error "PLY vertex count over the limit, before allocating" 2 "element vertex" -- render "$TMP/huge.json" -o "$TMP/hp.exr" --json
printf 'spectrad-brdf-table 1\ntheta_h 512\ntheta_d 512\nphi_d 512\nwavelengths 400,500,600\nend\n12345678' >"$TMP/huge.sbrdf"
expect_error "BRDF table asking for 3e9 values with 8 bytes of data" 2 "truncated" -- brdf albedo --model "table:$TMP/huge.sbrdf" --json
expect_error "render --size over 16 Mpixel" 2 "16 Mpixel" -- render --size 16384x16384 -o "$TMP/big.exr" --json
expect_error "render --spp 0" 2 "spp" -- render --spp 0 -o "$TMP/s0.exr" --json
expect_error "render --wavelengths 5000" 2 "wavelengths" -- render --wavelengths 5000 -o "$TMP/w.exr" --json
for f in bo bn tp hp big s0 w; do [ ! -e "$TMP/$f.exr" ] || bad "a rejected render left $f.exr"; done
# --- stress ---------------------------------------------------------------------------
expect_json "stress --quick JSON contract, no failures" 'd["cases"]>=10000 and d["failures"]==0 and d["nan"]==0 and d["inf"]==0 and all(set(["name","cases","failures","worst_rel_error"]) <= f.keys() for f in d["families"]) and any(f["name"].startswith("brdf.ggx") for f in d["families"])' -- stress --quick --json
expect_json "stress --family selects" 'all(f["name"].startswith("optics") for f in d["families"]) and len(d["families"])==1' -- stress --quick --family optics --json
expect_error "stress unknown family" 2 "no stress family" -- stress --family nope --json
"$BIN" stress --list | grep -q "^integrator$" && ok || bad "stress --list"
"$BIN" render --print-default-scene | python3 -c "import json,sys; d=json.load(sys.stdin); assert len(d['shapes'])>=17" && ok || bad "print default scene"

# sweep: the Fresnel reflectance of glass (n = 1.5) at 0, 20, ..., 80 deg from the amplitudes
# written here, in one process; a two-axis grid in order; a failing point ends it with nothing on stdout.
"$BIN" sweep angle-deg=0:80:5 -- optics fresnel --ior 1.5 >"$TMP/sweep.csv" && python3 - "$TMP/sweep.csv" <<'PY' && ok || bad "sweep: fresnel over angles as CSV"
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [float(r["angle-deg"]) for r in rows] == [0, 20, 40, 60, 80], rows
for r in rows:
    t = math.radians(float(r["angle-deg"])); ci = math.cos(t); ct = math.sqrt(1 - (math.sin(t) / 1.5) ** 2)
    rs = ((ci - 1.5 * ct) / (ci + 1.5 * ct)) ** 2; rp = ((1.5 * ci - ct) / (1.5 * ci + ct)) ** 2
    assert abs(float(r["R"]) - (rs + rp) / 2) < 1e-14, r
PY
expect_json "sweep: a two-axis grid, first axis slowest" '[(r["angle-deg"],r["ior-out"]) for r in d["rows"]]==[(0,1.33),(0,1.5),(30,1.33),(30,1.5),(60,1.33),(60,1.5)] and all(abs(r["angle_out_deg"]-math.degrees(math.asin(math.sin(math.radians(r["angle-deg"]))/r["ior-out"])))<1e-10 for r in d["rows"])' -- sweep angle-deg=0:60:3 ior-out=1.33:1.5:2 --json -- optics refract --ior-in 1
expect_json "sweep: a list of values put where {d} stands: the inverse-square law" '[r["d"] for r in d["rows"]]==[0.1,0.5,2,10] and all(abs(r["irradiance_W_m2"]-3/r["d"]**2)<=1e-13*r["irradiance_W_m2"] for r in d["rows"]) and list(d["rows"][0])==["d","source","irradiance_W_m2"]' -- sweep d=0.1,0.5,2,10 --json -- radiometry irradiance --source point --position 0,0,{d} --intensity 3
expect_error "sweep: a list with a non-number" 2 "is not a number" -- sweep d=0.1,x -- radiometry irradiance --source point --position 0,0,{d} --intensity 3
# sweep --plot: one line per field and per value of the other axes, the table unchanged.
if "$BIN" sweep angle-deg=0:90:31 ior=1.33,1.5,2.4 --plot "$TMP/sweep.svg" --y R,T -- optics fresnel >"$TMP/sweep-plot.csv" &&
   "$BIN" sweep angle-deg=0:90:31 ior=1.33,1.5,2.4 -- optics fresnel | cmp -s - "$TMP/sweep-plot.csv" &&
   python3 -c "
import sys, xml.etree.ElementTree as ET
r = ET.parse(sys.argv[1]).getroot()
lines = r.findall('{http://www.w3.org/2000/svg}polyline')
names = [t.text for t in r.findall('{http://www.w3.org/2000/svg}text')]
assert len(lines) == 6, len(lines)
assert all(len(l.get('points').split()) == 31 for l in lines)
assert 'R (ior=1.5)' in names and 'T (ior=2.4)' in names, names
" "$TMP/sweep.svg"; then ok; else bad "sweep --plot: 2 fields x 3 indices as 6 lines of 31 points"; fi
expect_error "sweep --plot: an unknown field is named, nothing written" 2 "field 'nope'" -- sweep angle-deg=0:90:4 --plot "$TMP/none.svg" --y nope -- optics fresnel --ior 1.5
if [ ! -e "$TMP/none.svg" ]; then ok; else bad "sweep --plot wrote a plot for a bad --y"; fi
expect_error "sweep --plot refuses to replace a plot without --force" 2 "--force" -- sweep angle-deg=0:90:4 --plot "$TMP/sweep.svg" -- optics fresnel --ior 1.5
expect_error "sweep: a failing point ends it" 2 "angle-deg=120" -- sweep angle-deg=0:120:3 -- optics fresnel --ior 1.5
expect_error "sweep: a bad axis" 2 "NAME=START:STOP:N" -- sweep angle-deg=0:80 -- optics fresnel --ior 1.5
expect_error "an unknown subcommand is named" 2 "'frobnicate' is not a subcommand of spectrad; use one of: color" -- frobnicate
expect_error "an unknown nested subcommand is named" 2 "'reflekt' is not a subcommand of spectrad optics; use one of: fresnel, refract, reflect" -- optics reflekt --json
expect_error "a missing subcommand lists them" 2 "spectrad radiometry needs a subcommand: solid-angle, irradiance, flux, blackbody, photons" -- radiometry
# --- fluorescence (issue 30) ------------------------------------------------------
expect_json "xyz of a fluorescent sticker: reflected + fluoresced, its share, whiteness" 'd["mode"]=="bispectral" and abs(d["Y"]-(d["bispectral"]["reflected"][1]+d["bispectral"]["fluoresced"][1]))<1e-9 and 0.1<d["bispectral"]["fluorescent_share"]<0.3 and d["bispectral"]["whiteness"]["valid"] is False' -- color xyz --bispectral postit-yellow --illuminant D65 --json
expect_error "xyz of a fluorescent sample needs a light" 2 "--illuminant" -- color xyz --bispectral postit-pink
printf 'out_nm\\in_nm,400,410,420\n400,0.5,0,0\n410,0.1,oops,0\n420,0.2,0.3,0.5\n' > "$TMP/m_bad.csv"
expect_error "a matrix cell that is not a number: file, line and column" 2 "m_bad.csv:3: field '410 nm'" -- color xyz --bispectral "$TMP/m_bad.csv" --illuminant D65
printf 'out_nm\\in_nm,400,410,420\n400,0.5,0\n' > "$TMP/m_short.csv"
expect_error "a matrix row of the wrong shape" 2 "m_short.csv:2: field 'row'" -- color xyz --bispectral "$TMP/m_short.csv" --illuminant D65
printf 'out_nm\\in_nm,340,350,360\n350,0.5,0.5,0\n360,0,0,0.5\n' > "$TMP/m_uv.csv"
expect_error "emission outside the observer's range" 2 "outside the observer" -- color xyz --bispectral "$TMP/m_uv.csv" --illuminant D65
printf 'out_nm\\in_nm,400,410,420\n410,0.5,0,0\n400,0.1,0.5,0\n' > "$TMP/m_dec.csv"
cat > "$TMP/fl_scene.json" <<EOF2
{"camera": {"eye": [0, -3, 2], "look_at": [0, 0, 0], "width": 8, "height": 6},
 "materials": [{"name": "m", "type": "fluorescent", "matrix": "m_dec.csv"}],
 "shapes": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "m"}],
 "lights": [{"type": "point", "position": [0, 0, 1], "intensity": {"spectrum": "D65", "intensity_cd": 1}}]}
EOF2
expect_error "a scene's matrix whose wavelengths decrease: file, line, field; nothing written" 2 "m_dec.csv:3: field 'out_nm'" -- render "$TMP/fl_scene.json" -o "$TMP/fl_bad.exr"
if [ ! -e "$TMP/fl_bad.exr" ]; then ok; else bad "a refused fluorescent scene wrote its EXR"; fi
sed -i 's/m_dec.csv/postit-pink/' "$TMP/fl_scene.json"
expect_json "a fluorescent scene renders: its matrix reported, --fluorescence split taken" 'd["fluorescence"]=="split" and d["fluorescent_materials"][0]["matrix"]=="postit-pink" and d["fluorescent_materials"][0]["rgb_model"].startswith("matrix") and d["counters"]["nan"]==0' -- render "$TMP/fl_scene.json" -o "$TMP/fl.exr" --spp 4 --fluorescence split --json --quiet
# --- pbrt-v4 import (issue 31) -----------------------------------------------------
PB="$ROOT/tests/scene/data/pbrt"
printf 'LookAt 0 -4 1  0 0 0.5  0 0 1\nCamera "perspective"\nFilm "rgb" "integer xresolution" [8] "integer yresolution" [6]\nWorldBegin\nLightSource "point" "point3 from" [1 -2 3]\nShape "cylinder"\nShape "sphere" "float radius" [0.5]\n' > "$TMP/cyl.pbrt"
expect_error "pbrt: an unsupported shape is named with its file and line; nothing written" 2 "cyl.pbrt:6: field 'Shape \"cylinder\"'" -- render "$TMP/cyl.pbrt" -o "$TMP/cyl.exr"
if [ ! -e "$TMP/cyl.exr" ]; then ok; else bad "a refused pbrt scene wrote its EXR"; fi
expect_json "pbrt --lenient renders and lists the skipped shape with its line" 'd["import"]["format"]=="pbrt-v4" and d["import"]["skipped"][0]["line"]==6 and d["import"]["skipped"][0]["item"]=="Shape \"cylinder\""' -- render "$TMP/cyl.pbrt" -o "$TMP/cyl.exr" --spp 2 --lenient --json --quiet
mkdir -p "$TMP/conv"
expect_json "convert writes the JSON scene with its files relative to the output" 'd["shapes"]==3 and d["output"].endswith("meshes.json")' -- convert "$PB/meshes.pbrt" -o "$TMP/conv/meshes.json" --json
"$PYJS" "$ROOT/tests/cli/validate_scene.py" "$ROOT/docs/scene.schema.json" "$TMP/conv/meshes.json" && ok || bad "a converted scene does not validate against the schema"
python3 -c "import json,os,sys; s=json.load(open(sys.argv[1])); f=[x['file'] for x in s['shapes'] if 'file' in x][0]; sys.exit(0 if not os.path.isabs(f) and os.path.isfile(os.path.join(os.path.dirname(sys.argv[1]), f)) else 1)" "$TMP/conv/meshes.json" && ok || bad "convert's mesh file is not relative to the output"
"$BIN" render "$TMP/conv/meshes.json" -o "$TMP/conv/a.exr" --spp 2 --seed 4 --no-png --json --quiet > "$TMP/conv/a.json" 2>/dev/null && ok || bad "the converted scene does not render"
"$BIN" render "$PB/meshes.pbrt" -o "$TMP/conv/b.exr" --spp 2 --seed 4 --no-png --json --quiet > "$TMP/conv/b.json" 2>/dev/null && ok || bad "the pbrt scene does not render"
expect_json "the converted scene renders the pbrt scene's image (Delta E 0 everywhere)" 'd["delta_e2000"]["max"]==0' -- compare "$TMP/conv/a.exr" "$TMP/conv/b.exr" --layer-a XYZ --layer-b XYZ -o "$TMP/conv/ab.exr" --no-png --json
expect_error "convert refuses to replace its output without --force" 2 "force" -- convert "$PB/meshes.pbrt" -o "$TMP/conv/meshes.json"
expect_error "convert names what it cannot read" 2 "cyl.pbrt:6" -- convert "$TMP/cyl.pbrt"
printf '<scene version="3.0.0">\n<sensor type="perspective"><float name="fov" value="40"/></sensor>\n<shape type="sphere"><bsdf type="roughplastic"/></shape>\n<emitter type="constant"><spectrum name="radiance" value="1"/></emitter>\n</scene>\n' > "$TMP/pl.xml"
expect_error "Mitsuba: an unsupported BSDF is named with its file and line" 2 "pl.xml:3: field 'bsdf \"roughplastic\"'" -- render "$TMP/pl.xml" -o "$TMP/pl.exr"
expect_json "Mitsuba --lenient renders with the default diffuse and lists the BSDF" 'd["import"]["format"]=="mitsuba3" and d["import"]["skipped"][0]["line"]==3 and "default diffuse" in d["import"]["skipped"][0]["reason"]' -- render "$TMP/pl.xml" -o "$TMP/pl.exr" --size 8x6 --spp 2 --lenient --json --quiet
"$BIN" --help >/dev/null && ok || bad "--help exit 0"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
