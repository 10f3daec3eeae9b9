#!/bin/sh
# The command line on real files: templates at default and 1M-node density, decks
# converted to themselves byte for byte, every GLB through the Khronos validator, and
# bad input with its exit code and a message naming the file (and line).
# usage: cli.sh MORPHCAM TOOLS_DIR SHARED_DATA OUT_DIR STUDIO_FRAME
set -u
M=$1 TOOLS=$2 DATA=$3 OUT=$4 STUDIO=$5
rm -rf "$OUT" && mkdir -p "$OUT" && cd "$OUT" || exit 1
fail=0
check() { # check WHAT CONDITION...
  what=$1; shift
  if "$@"; then echo "ok   $what"; else echo "FAIL $what"; fail=1; fi
}
expect_exit() { # expect_exit CODE NEEDLE CMD...
  code=$1 needle=$2; shift 2
  "$@" >out.txt 2>err.txt; rc=$?
  if [ "$rc" = "$code" ] && grep -qF -- "$needle" err.txt; then echo "ok   exit $code: $*"
  else echo "FAIL exit $rc (want $code, '$needle'): $*"; cat err.txt; fail=1; fi
}
validate() {
  if [ ! -f "$TOOLS/node_modules/gltf-validator/package.json" ]; then
    echo "FAIL the glTF validator is not installed ($TOOLS); run make tools"; fail=1; return
  fi
  node "$TOOLS/validate_gltf.js" "$@" || fail=1
}

check "help" "$M" --help
expect_exit 2 "unknown command" "$M" frobnicate
expect_exit 2 "needs -o" "$M" template sedan
expect_exit 2 "--nodes" "$M" template sedan --nodes many -o x.k

# templates
for f in sedan.k sedan.bdf sedan.inp sedan.obj sedan.stl sedan.glb sedan.gltf; do
  check "template sedan -o $f" "$M" template sedan -o $f
done
check "template leaf" "$M" template leaf -o leaf.glb
check "template sedan 1M nodes (deck)" "$M" template sedan --nodes 1000000 -o big.k
check "template sedan 1M nodes (glb)" "$M" template sedan --nodes 1000000 -o big.glb
"$M" info big.k >big.txt 2>&1
nodes=$(awk '/^nodes/ {print $2}' big.txt)
check "1M-node deck reads back with about 1e6 nodes ($nodes)" [ "${nodes:-0}" -gt 900000 ] && [ "${nodes:-0}" -lt 1100000 ]
check "info sedan.k" "$M" info sedan.k
"$M" info sedan.k >info.txt 2>&1; check "info names the feature codes" grep -q roof_front info.txt
for f in sedan.bdf sedan.inp sedan.obj sedan.stl sedan.glb; do
  check "convert $f to glb" "$M" convert $f conv_$(echo $f | tr . _).glb
done

# real decks: to themselves byte for byte, and to glTF
if [ -d "$DATA/meshes" ]; then
  for d in lsdyna_car6_crash_lsopt.k nastran_plate_pyNastran.bdf nastran_bwb_geom_pyNastran.blk; do
    ext=${d##*.}
    check "convert $d to itself" "$M" convert "$DATA/meshes/$d" self.$ext
    check "$d comes out byte for byte" cmp -s "$DATA/meshes/$d" self.$ext
    check "convert $d to glb" "$M" convert "$DATA/meshes/$d" real_${d%%.*}.glb
  done
  check "convert STL to glb" "$M" convert "$DATA/meshes/ahmed_body_raw.stl" ahmed.glb
  check "convert OBJ to glb" "$M" convert "$DATA/meshes/lowpoly_sedan_dala00/car.obj" lowpoly.glb
  check "info on the crash deck" "$M" info "$DATA/meshes/lsdyna_car6_crash_lsopt.k"
else
  echo "skip real decks: $DATA/meshes not found"
fi

validate *.glb sedan.gltf

# template inspect: profile.json and profile.png; edited feature pins; detected features
check "inspect sedan" "$M" template inspect sedan.k -o insp_sedan
check "profile.json and profile.png written" [ -s insp_sedan/profile.json ] && [ -s insp_sedan/profile.png ]
check "profile.json parses and has 13 codes (the arch tops hide behind the wheels)" node -e '
  const p = JSON.parse(require("fs").readFileSync("insp_sedan/profile.json"));
  const names = p.features.map((f) => f.name);
  if (names.length !== 13 || !names.includes("roof_front") || names.includes("front_arch") || p.cb0.counts.join() !== "12,6,2") process.exit(1);'
check "template sedan --open-arches" "$M" template sedan --open-arches -o buck.k
check "inspect the open-arch buck" "$M" template inspect buck.k -o insp_buck
check "the buck shows all 15 codes" node -e '
  const p = JSON.parse(require("fs").readFileSync("insp_buck/profile.json"));
  process.exit(p.features.length === 15 && p.features.some((f) => f.name === "front_arch") ? 0 : 1)'
node -e '
  const p = JSON.parse(require("fs").readFileSync("insp_sedan/profile.json"));
  const f = p.features.find((f) => f.name === "nose");
  console.log(JSON.stringify({features: [{name: "nose", uv: [f.uv[0] + 5, f.uv[1] + 300]}, {name: "code_mirror", uv: [0, 0]}]}));' >pins.json
check "inspect with edited pins" "$M" template inspect sedan.k --features pins.json -o insp_pins
check "the pinned nose moved and the new pin exists" node -e '
  const a = JSON.parse(require("fs").readFileSync("insp_sedan/profile.json")), b = JSON.parse(require("fs").readFileSync("insp_pins/profile.json"));
  const na = a.features.find((f) => f.name === "nose"), nb = b.features.find((f) => f.name === "nose");
  if (!nb || Math.abs(nb.uv[1] - na.uv[1]) < 100 || !b.features.find((f) => f.name === "code_mirror")) process.exit(1);'
check "inspect leaf (plan view chosen)" "$M" template inspect leaf.glb -o insp_leaf
check "leaf profile is a plan view" grep -q '"kind":[[:space:]]*"plan"' insp_leaf/profile.json
check "inspect with a B-spline lattice" "$M" template inspect sedan.obj --basis bspline --lattice 10,5,3 -o insp_bs
if [ -d "$DATA/meshes" ]; then
  check "inspect the crash deck (features detected)" "$M" template inspect "$DATA/meshes/lsdyna_car6_crash_lsopt.k" -o insp_car6
  check "inspect a Y-up OBJ" "$M" template inspect "$DATA/meshes/lowpoly_sedan_dala00/car.obj" -o insp_obj
fi
printf '{"features": [{"name": "nose", "uv": [1, 2]},\n  {"name": 5}\n' >bad_pins.json
expect_exit 2 "bad_pins.json" "$M" template inspect sedan.k --features bad_pins.json -o insp_bad
printf '*KEYWORD\n*NODE\n1,0,0,0\n2,1,1,1\n3,2,2,2\n*END\n' >line.k
expect_exit 2 "no extent in two directions" "$M" template inspect line.k -o insp_line
expect_exit 2 "unknown view" "$M" template inspect sedan.k --view oblique -o x

# image to contour on the project's own sample render; gvf fields; bad images
SAMPLE="$TOOLS/../data/samples/sedan_side.png"
check "contour of the sample render" "$M" contour "$SAMPLE" -o sample.csv --overlay sample_overlay.png
check "contour.csv has the x,y header and a point per pixel" sh -c 'head -1 sample.csv | grep -qx "x,y" && [ $(wc -l <sample.csv) -gt 2000 ]'
check "overlay written" [ -s sample_overlay.png ]
check "contour --debug" "$M" contour "$SAMPLE" -o dbg.csv --debug dbg
check "debug pictures written" sh -c '[ -s dbg/edge.png ] && [ -s dbg/gvf.png ] && [ -s dbg/mask.png ] && [ -s dbg/gvf.pfm ]'
check "gvf (fast)" "$M" gvf "$SAMPLE" -o field.pfm --edge-out edge.pfm
check "gvf PFM is 3 channels of floats" node -e '
  const b = require("fs").readFileSync("field.pfm"); const h = b.toString("latin1", 0, 40).split("\n");
  const [w, hh] = h[1].split(" ").map(Number); const off = h[0].length + h[1].length + h[2].length + 3;
  if (h[0] !== "PF" || b.length !== off + 12 * w * hh) process.exit(1);'
check "gvf --edge with the reference scheme" "$M" gvf --edge edge.pfm --scheme reference --iterations 20 -o field_ref.pfm
node -e 'const fs=require("fs"); const w=64,h=48, hdr=Buffer.from(`P6\n${w} ${h}\n255\n`); const px=Buffer.alloc(w*h*3, 200); fs.writeFileSync("blank.ppm", Buffer.concat([hdr, px]));'
expect_exit 2 "no object found" "$M" contour blank.ppm -o blank.csv
check "nothing written for a blank frame" [ ! -e blank.csv ]
head -c 2000 /dev/urandom >noise.png
expect_exit 2 "noise.png" "$M" contour noise.png -o n.csv
expect_exit 2 "not a Portable Float Map" "$M" gvf --edge noise.png -o x.pfm
# real photographs (white or light studio backdrops with a soft shadow under the car, and
# the Ramcharger outdoors, which auto segments by GrabCut): the
# contour's height/length ratio against the manifest's true sizes, within 6 % (the
# CR-V's contour takes in its roof's shark-fin antenna, 1.2 % of its height, and the
# camera's height adds some), a run on one of them that exports (not folded), and a
# run on the Rivian (a dark contact shadow between its wheels, now left out with the
# floor under it): it either exports a valid model or says it folded (exit 1, no model
# written, a stale one removed)
if [ -d "$DATA/car_photos" ]; then
  for c in "pk_2026_Rivian_R1S.png 5100 1963" "pk_Tesla_Model_YL.jpg 4976 1669" "pk_2026_Honda_CR-V.jpg 4694 1689" \
           "pk_1987_Dodge_Ramcharger.jpg 4689 1913"; do
    set -- $c
    check "contour of the real photo $1" "$M" contour "$DATA/car_photos/$1" -o real.csv
    check "$1: height/length within 6 % of the true $3/$2" node -e '
      const p = require("fs").readFileSync("real.csv", "utf8").trim().split("\n").slice(1).map(l => l.split(",").map(Number));
      const xs = p.map(q => q[0]), ys = p.map(q => q[1]);
      const r = (Math.max(...ys) - Math.min(...ys)) / (Math.max(...xs) - Math.min(...xs)), t = Number(process.argv[2]) / Number(process.argv[1]);
      console.log(process.argv[3] + ": height/length " + r.toFixed(4) + ", true " + t.toFixed(4));
      if (Math.abs(r / t - 1) > 0.06) process.exit(1);' "$2" "$3" "$1"
  done
  # the CR-V's roof spoiler overhangs its rear window, a white pocket under it: the contour
  # goes in under it (the pocket's inner corner at (557, 31)); a curve from the roof to the
  # window, taken for a dip under a band, went 9 px out over the white
  check "contour of the CR-V" "$M" contour "$DATA/car_photos/pk_2026_Honda_CR-V.jpg" -o crv.csv
  check "the CR-V's contour goes in under its spoiler" node -e '
    const p = require("fs").readFileSync("crv.csv", "utf8").trim().split("\n").slice(1).map(l => l.split(",").map(Number));
    process.exit(Math.min(...p.map(q => Math.hypot(q[0] - 557, q[1] - 31))) < 2 ? 0 : 1)'
  # a scene, not a studio (sky, hills and a dirt floor behind the Ramcharger; trees and a
  # test track behind two cars): auto finds the object by GrabCut and says so; the run on
  # the street exports a morph of the nearer, larger car
  check "the Ramcharger's scene: the object found by GrabCut" sh -c '"$0" contour "$1" -o scene.csv | grep -q "by GrabCut"' \
    "$M" "$DATA/car_photos/pk_1987_Dodge_Ramcharger.jpg"
  check "run on a street scene exports a morph" "$M" run --template sedan \
    --image "$DATA/car_photos/rembg_car-3_two_cars_street.jpg" -o run_street
  validate run_street/model.glb
  check "its report says GrabCut found the object" grep -q '"object_found_by":.*"grabcut"' run_street/report.json
  mkdir -p run_street_bd && echo "a previous run's" >run_street_bd/model.glb # must not outlive a run that fails
  check "and the backdrop model alone does not find it (no export, the stale model removed)" sh -c '! "$0" run --template sedan --image "$1" \
    -o run_street_bd --segment backdrop >/dev/null 2>&1 && [ ! -e run_street_bd/model.glb ]' \
    "$M" "$DATA/car_photos/rembg_car-3_two_cars_street.jpg"
  # (that contour is the street's, not the car's: the fit misses it by far more than 8 %
  # of the length, and says so rather than export a morph of the street)
  check "the backdrop model's contour is said to be missed, not exported as a morph" sh -c \
    'grep -q "\"status\":.*\"contour missed\"" run_street_bd/report.json'
  expect_exit 2 "--segment wants auto, backdrop or grabcut" "$M" run --template sedan \
    --image "$DATA/car_photos/rembg_car-3_two_cars_street.jpg" -o run_x --segment magic
  "$M" run --template sedan --image "$DATA/car_photos/pk_Tesla_Model_YL.jpg" -o run_tesla >/dev/null 2>tesla.err
  check "run on the real Tesla photo exports a morph, not a rough one" sh -c '[ -f run_tesla/model.glb ] &&
    ! grep -q "rough morph" tesla.err && grep -q "\"warnings\":.*\[\]" run_tesla/report.json'
  # a 1 px change on its roof once slid the fit's codes along by one, roof_front onto the
  # windscreen's base (542 elements past an error limit): no two codes on one spot
  check "the Tesla's roof_front is the windscreen's top, not its base" node -e '
    const r = JSON.parse(require("fs").readFileSync("run_tesla/report.json"));
    const f = r.features.find(x => x.name === "roof_front"), w = r.features.find(x => x.name === "windshield_base");
    process.exit(f && w && Math.hypot(f.x_px - w.x_px, f.y_px - w.y_px) > 200 ? 0 : 1)'
  # the Bronco (a lifted truck on oversize tyres): exported, but said to be rough
  "$M" run --template sedan --image "$DATA/car_photos/pk_1979_Ford_Bronco.png" -o run_bronco >/dev/null 2>bronco.err; rc=$?
  check "run on the Bronco: exit 0, a rough morph, said on stderr and in the report" sh -c '[ "$0" = 0 ] &&
    grep -q "warning: a rough morph" bronco.err && grep -q "\"warnings\":.*rough morph" run_bronco/report.json' "$rc"
  # facing: the Bronco faces right, the Hummer (a panelled wall behind it, GrabCut) left; on
  # both boxy bodies the better fit alone took the wrong one, the lower end (the hood) does not
  check "the Bronco is fitted mirrored (it faces right)" grep -q '"mirrored":[[:space:]]*true' run_bronco/report.json
  # its roof runs on to the tail: the corner at the windshield's top is roof_front (the
  # pixel read off the photo), whichever roof code the first polyline turned the wrong way
  check "the Bronco's roof_front is the windshield's top, roof_rear behind it" node -e '
    const r = JSON.parse(require("fs").readFileSync("run_bronco/report.json"));
    const f = r.features.find(x => x.name === "roof_front"), b = r.features.find(x => x.name === "roof_rear");
    process.exit(f && b && Math.hypot(f.x_px - 863, f.y_px - 240) < 25 && b.x_px < 600 ? 0 : 1)'
  check "run on the Hummer exports a morph, not mirrored (it faces left)" sh -c '"$0" run --template sedan --image "$1" \
    -o run_hummer >/dev/null && grep -q "\"mirrored\":[[:space:]]*false" run_hummer/report.json' \
    "$M" "$DATA/car_photos/pk_2026_GMC_HUMMER_EV_SUV.jpg"
  validate run_hummer/model.glb
  validate run_tesla/model.glb
  # the RAV4 (a tall rear on a short slope): the free DFFD folded 42 elements there; under
  # the stretch bound no element is squeezed past 1 / 0.15, and the morph exports
  "$M" run --template sedan --image "$DATA/car_photos/pk_2026_Toyota_RAV4.png" -o run_rav4 >rav4.out 2>&1; rc=$?
  check "run on the RAV4: exit 0, nothing inverted (the stretch bound)" sh -c '[ "$0" = 0 ] &&
    grep -q ", 0 inverted by the morph" rav4.out && [ -s run_rav4/model.glb ]' "$rc"
  validate run_rav4/model.glb
  mkdir -p run_rivian && echo "a previous run's" >run_rivian/model.glb # must not outlive a run that folds
  "$M" run --template sedan --image "$DATA/car_photos/pk_2026_Rivian_R1S.png" -o run_rivian >/dev/null 2>rivian.err; rc=$?
  if [ $rc = 0 ]; then
    validate run_rivian/model.glb
  else
    check "run on the Rivian: exit 1, folded, said so, no model (the stale one removed)" sh -c '[ "$0" = 1 ] && grep -q "inverts or collapses" rivian.err &&
      grep -q "\"status\":.*\"inverted elements\"" run_rivian/report.json && [ ! -e run_rivian/model.glb ]' "$rc"
  fi
else
  echo "skip real photos: $DATA/car_photos not found"
fi
check "a generated frame with a soft shadow" "$STUDIO" 3s 0 5 shadow.png
check "and its empty studio" "$STUDIO" 3sp 0 5 plate.png
check "contour --background PLATE" "$M" contour shadow.png --background plate.png -o plate.csv
check "the shadow left the object" sh -c '"$0" contour shadow.png --background plate.png -o plate2.csv | grep -q "shadow [1-9]"' "$M"
expect_exit 2 "the plate is" "$M" contour shadow.png --background "$SAMPLE" -o x.csv
expect_exit 2 "--min-width wants a width" "$M" contour "$SAMPLE" -o w.csv --min-width wide
check "contour --min-width --keep-shadow" "$M" contour "$SAMPLE" -o mw.csv --min-width 12 --keep-shadow

# fit and morph: the whole run on the bundled studio photo (a generated coupe), the
# demo, the morphed deck against the template's (only coordinates may differ), deform
# with the saved lattice, bad input
PHOTO="$TOOLS/../data/samples/studio_coupe.png"
check "run --template sedan" "$M" run --template sedan --image "$PHOTO" -o run_sedan
check "run wrote its six files" sh -c 'for f in model.glb model.k contour.csv overlay.png cb1.json report.json; do [ -s run_sedan/$f ] || exit 1; done'
validate run_sedan/model.glb
check "model.glb has the wheels as nodes wheel_*" node -e '
  const b = require("fs").readFileSync("run_sedan/model.glb"); const n = b.readUInt32LE(12);
  const j = JSON.parse(b.slice(20, 20 + n).toString());
  const w = j.nodes.filter(x => /^wheel_/.test(x.name)); process.exit(w.length === 4 ? 0 : 1)'
check "report.json: status ok, 13 features with confidence, deviations, quality, times" node -e '
  const r = JSON.parse(require("fs").readFileSync("run_sedan/report.json"));
  const ok = r.status === "ok" && r.features.length === 13 && r.features.every(f => f.confidence >= 0 && f.confidence <= 1)
    && r.deviation.length === 13 && r.quality.after.length === r.quality.before.length && r.times_ms.fit.dffd >= 0
    && r.quality.inverted_by_morph === 0 && r.alignment.facing === "left"
    && ["held", "eased", "free"].includes(r.fit.codes) && r.features.every(f => typeof f.inferred === "boolean");
  process.exit(ok ? 0 : 1)'
"$M" template sedan -o tmpl.k >/dev/null
check "the morphed deck differs from the template only in node coordinates" sh -c '
  strip() { awk -F, "/^\*/ { node = (\$0 ~ /^\*NODE/) } { if (node && \$0 !~ /^[*$]/) { if (NF > 1) { printf \"%s\", \$1; for (i = 5; i <= NF; i++) printf \",%s\", \$i; print \"\" } else print substr(\$0, 1, 8) } else print }" "$1"; }
  strip tmpl.k >a.txt; strip run_sedan/model.k >b.txt; cmp -s a.txt b.txt && ! cmp -s tmpl.k run_sedan/model.k'
check "deform the template with the saved lattice" "$M" deform tmpl.k --lattice run_sedan/cb1.json -o deformed.k
check "deform moves the body nodes where run did (wheels move rigidly in run)" node -e '
  const fs = require("fs");
  const read = f => { const m = new Map(); let node = false;
    for (const l of fs.readFileSync(f, "utf8").split("\n")) {
      if (l[0] === "*") { node = l.startsWith("*NODE"); continue; }
      if (node && l[0] !== "$" && l.length > 8) m.set(+l.slice(0, 8), [+l.slice(8, 24), +l.slice(24, 40), +l.slice(40, 56)]); }
    return m; };
  const a = read("deformed.k"), b = read("run_sedan/model.k"); let same = 0, total = 0;
  for (const [id, p] of a) { const q = b.get(id); total++; if (Math.hypot(p[0]-q[0], p[1]-q[1], p[2]-q[2]) < 1e-6) same++; }
  process.exit(total > 90000 && same > 0.95 * total ? 0 : 1)'
check "demo" "$M" demo -o demo_out
check "demo wrote a morphed sedan" [ -s demo_out/model.glb ] && [ -s demo_out/overlay.png ]
validate demo_out/model.glb
check "a generated photo of a clay buck (open arches, no wheels)" "$STUDIO" 0o 0 4 buck.png
check "run on the buck" "$M" run --template sedan --image buck.png -o run_buck
validate run_buck/model.glb
check "the buck's run found open arches and left the wheels out" node -e '
  const fs = require("fs"), r = JSON.parse(fs.readFileSync("run_buck/report.json"));
  const b = fs.readFileSync("run_buck/model.glb"), j = JSON.parse(b.slice(20, 20 + b.readUInt32LE(12)).toString());
  process.exit(/^open/.test(r.arches) && r.features.length === 15 && !j.nodes.some(x => /^wheel_/.test(x.name)) ? 0 : 1)'
check "a generated leaf photo" "$STUDIO" 4 0 3 leaf.png
check "run the leaf template on it" "$M" run --template leaf --image leaf.png -o run_leaf
validate run_leaf/model.glb
if [ -d "$DATA/meshes" ]; then
  check "deform a real crash deck with the lattice" "$M" deform "$DATA/meshes/lsdyna_car6_crash_lsopt.k" --lattice run_sedan/cb1.json -o car6_deformed.k
  check "the deformed real deck differs only in node coordinates" sh -c '
    strip() { awk -F, "/^\*/ { node = (\$0 ~ /^\*NODE/) } { if (node && \$0 !~ /^[*$]/) { if (NF > 1) { printf \"%s\", \$1; for (i = 5; i <= NF; i++) printf \",%s\", \$i; print \"\" } else print substr(\$0, 1, 8) } else print }" "$1"; }
    strip "$0" >a.txt; strip car6_deformed.k >b.txt; cmp -s a.txt b.txt' "$DATA/meshes/lsdyna_car6_crash_lsopt.k"
fi
expect_exit 2 "needs --template" "$M" run --image "$PHOTO" -o x
expect_exit 2 "missing.png" "$M" run --template sedan --image missing.png -o x
expect_exit 2 "no object found" "$M" run --template sedan --image blank.ppm -o run_blank
check "nothing written for a photo without an object" [ ! -e run_blank/model.glb ]
expect_exit 2 "--mm-per-px" "$M" run --template sedan --image "$PHOTO" --scale calib -o x
expect_exit 2 "unknown --scale" "$M" run --template sedan --image "$PHOTO" --scale huge -o x
printf '{"pins": {"nose": [1]}}' >bad_run_pins.json
expect_exit 2 "bad_run_pins.json: pin \"nose\"" "$M" run --template sedan --image "$PHOTO" --features bad_run_pins.json -o x
printf '{"pins": {"spoiler": [100, 200]}}' >unknown_pin.json
expect_exit 2 "spoiler" "$M" run --template sedan --image "$PHOTO" --features unknown_pin.json -o x
printf '{"counts": [20, 8]}' >bad_lattice.json
expect_exit 2 "bad_lattice.json: \"counts\"" "$M" deform tmpl.k --lattice bad_lattice.json -o x.k
expect_exit 2 "a --fixed node set" "$M" run --template sedan --image "$PHOTO" --fixed no_such_set -o x
expect_exit 2 "does not exist in the template" "$M" run --template sedan --image "$PHOTO" --rigid no_such_part -o x
printf '{"pins": {"nose": [150, 470]}}' >pins_run.json
check "run with a pinned nose and a fixed set" "$M" run --template sedan --image "$PHOTO" --features pins_run.json --fixed tail -o run_pinned
check "the pin is in the report, on the contour nearest the pixel" node -e '
  const r = JSON.parse(require("fs").readFileSync("run_pinned/report.json"));
  const f = r.features.find(x => x.name === "nose");
  process.exit(f && f.pinned && Math.hypot(f.x_px - 150, f.y_px - 470) < 6 ? 0 : 1)'

# bad input: exit 2, file (and line) named, nothing written
expect_exit 2 "missing.k" "$M" info missing.k
: >empty.k
expect_exit 2 "empty.k: the file is empty" "$M" info empty.k
printf '*KEYWORD\n*NODE\n1,0,0,0\n2,nan,0,0\n' >nan.k
expect_exit 2 "nan.k:4:" "$M" convert nan.k nan_out.glb
check "no output left behind for a bad input" [ ! -e nan_out.glb ]
head -c 3000 /dev/urandom >garbage.bdf
expect_exit 2 "garbage.bdf" "$M" info garbage.bdf
printf 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n' >cut.stl
expect_exit 2 "cut.stl" "$M" info cut.stl
expect_exit 2 "unknown mesh format" "$M" info notes.txt
expect_exit 2 "unknown output format" "$M" convert sedan.k out.xyz
exit $fail
