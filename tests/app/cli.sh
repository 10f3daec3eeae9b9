#!/bin/sh
# The command line on real files: templates at default and 1M-node density, decks
# converted to themselves byte for byte, every GLB through the Khronos validator, and
# bad input with its exit code and a message naming the file (and line).
# usage: cli.sh MORPHCAM TOOLS_DIR SHARED_DATA OUT_DIR
set -u
M=$1 TOOLS=$2 DATA=$3 OUT=$4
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
check "profile.json parses and has the 15 codes" node -e '
  const p = JSON.parse(require("fs").readFileSync("insp_sedan/profile.json"));
  const names = p.features.map((f) => f.name);
  if (names.length !== 15 || !names.includes("roof_front") || p.cb0.counts.join() !== "12,6,2") process.exit(1);'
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
