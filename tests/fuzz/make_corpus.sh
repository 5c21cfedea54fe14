#!/usr/bin/env bash
# Regenerates the seed corpus of the fuzz harnesses, tests/fuzz/corpus/<harness>/:
#   fuzz_scene_loader  every scenes/*.json and scenes/demos/*.json, and the small hand-made inputs below
#                      (scene text, then a NUL byte and `--set` override lines);
#   fuzz_checkpoint    real checkpoints written by the program on two tiny scenes (20 and 3 disks, a few
#                      hundred steps), and truncated or altered copies;
#   fuzz_snapshots     the snapshots.bin of the first tiny run, and truncated or altered copies;
#   fuzz_state_files   the second tiny run's state exported as CSV, and hand-made CSVs and LAMMPS dumps.
# Run it again whenever the checkpoint or snapshots format changes (the program must be a build of the
# current tree). It writes nothing but those four folders (the runs go to a temporary folder).
#
# Usage: tests/fuzz/make_corpus.sh [PROGRAM]    PROGRAM: a normal build of this tree (default build/debrisbox)
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
program=${1:-$root/build/debrisbox}
if [[ ! -x $program ]]; then
  echo "make_corpus.sh: no program at $program; build one first, e.g." >&2
  echo "  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j2 --target debrisbox" >&2
  exit 2
fi
program=$(cd "$(dirname "$program")" && pwd)/$(basename "$program")
corpus=$here/corpus
work=$(mktemp -d "${TMPDIR:-/tmp}/debrisbox-corpus.XXXXXX")
trap 'rm -rf "$work"' EXIT

# ---- helpers ----------------------------------------------------------------------------------------
size_of() { stat -c %s "$1"; }
# cut SRC DST N: the first N bytes of SRC
cut_to() { head -c "$3" "$1" > "$2"; }
# poke FILE OFFSET BYTE(octal escape, e.g. '\001'): overwrite one byte
poke() { printf "$3" | dd of="$1" bs=1 seek="$2" conv=notrunc status=none; }
# u64 FILE OFFSET: the little-endian u64 at OFFSET
u64() { od -An -t u8 -j "$2" -N 8 "$1" | tr -d ' '; }

# ---- fuzz_scene_loader ------------------------------------------------------------------------------
d=$corpus/fuzz_scene_loader
rm -rf "$d" && mkdir -p "$d"
for f in "$root"/scenes/*.json "$root"/scenes/demos/*.json; do cp "$f" "$d/scene_$(basename "$f")"; done

minimal='{"particles":{"list":[{"position":[0,1],"radius":0.5},{"position":[1.2,1],"radius":0.5,"velocity":[-1,0]}]},
"contact":{"particle_particle":{"kn":1e6,"ks":5e5,"mu":0.5,"restitution":0.5}},"time":{"dt":1e-4,"end":1}}'
# seed NAME SCENE [OVERRIDE...]: the scene text, then (with overrides) a NUL and one override per line
seed() {
  local name=$1 text=$2
  shift 2
  {
    printf '%s' "$text"
    if (($# > 0)); then
      printf '\0'
      printf '%s\n' "$@"
    fi
  } > "$d/$name"
}
seed minimal "$minimal"
seed overrides_numbers "$minimal" '/time/end=3' '/time/output_interval=0.5' '/particles/list/1/velocity=[2, -0.5]'
seed overrides_new_blocks "$minimal" '/damping/translational=100' '/water/density=1000' \
  '/water/drag_coefficients=[{"below_radius": 0.3, "cd": 0.7}, {"cd": 0.9}]'
seed overrides_strings "$minimal" '/name=plain word' '/description="quoted"' '/material={"density": 2650}'
seed overrides_bad "$minimal" '/time/dt=1e400' '/particles/list/7/radius=1' '/a~2b=1' 'no-slash=1'
seed overrides_array_elements "$minimal" '/particles/list/0/radius=0.25' '/particles/list/0/fixed=true' \
  '/contact/particle_particle={"kn": 2e6, "ks": 1e6, "mu": 0.4, "eta_n": 100, "eta_s": 50}'
seed start_from '{"name":"chained","start":{"from":"compaction.json","at":"end","clock":0},
"gravity":[4.905,-8.496],"geometry":{"walls":[{"name":"bed","points":[[0,40],[0,0],[300,0]]}]},
"contact":{"particle_particle":{"kn":9e6,"ks":3e6,"mu":0.1,"eta_n":2000,"eta_s":1000},
"particle_wall":{"kn":9e6,"ks":3e6,"mu":0.1,"restitution":0.05}},"time":{"dt":2.5e-4,"end":5}}' \
  '/start/at=1.5' '/start/clock=0.5'
seed everything '{"name":"all_blocks","description":"every block once","gravity":[0,-9.81],"material":{"density":2650},
"particles":{"list":[{"position":[4.0,0.3],"radius":0.3,"fixed":true},{"position":[4.2,0.3],"radius":0.3,"fixed":true},
{"position":[4.3,1.5],"radius":0.25,"angular_velocity":1.0}],
"generator":{"region":{"min":[1,4],"max":[7,8]},"count":40,"median_radius":0.2,"sigma":0.3,"min_radius":0.1,
"max_radius":0.4,"seed":18446744073709551615,"velocity":[0,-1],"boulders":{"count":2,"radius":0.6}}},
"geometry":{"walls":[{"name":"floor","points":[[0,0],[10,0],[10,10],[0,10]],"closed":true,"record_forces":true,
"element_length":0.25},{"name":"lip","points":[[2,0],[3,1]]}]},
"contact":{"particle_particle":{"kn":1e7,"ks":3e6,"mu":0.3,"restitution":0.1},
"particle_wall":{"kn":1e7,"ks":3e6,"mu":0.3,"eta_n":1000,"eta_s":500}},
"water":{"density":1000,"drag_coefficients":[{"below_radius":0.2,"cd":0.7},{"below_radius":0.5,"cd":0.66},{"cd":0.8}],"gap":0.01},
"damping":{"translational":10,"rotational":1},"time":{"dt":1e-4,"end":2,"output_interval":0.01,"allow_unstable_dt":true},
"stop":{"kinetic_energy_per_particle":1,"after":0.5},
"analysis":{"bed":"floor","flow_direction":[1,-0.2],"profiles":{"times":[0.5,1],"half_width":2,"layers":4,"min_layer_count":3,
"section":5},"fields":{"times":[0,1]},"plain_start":5,"deposit_velocity":0.2,"head_count":10,"radius_class_width":0.1,
"wall_alpha":1.5,"wall_dense_fraction":0.3},
"domain":{"min":[-5,-5],"max":[15,20]},"watchdog":{"max_overlap_ratio":1.8,"energy_tolerance":0.1,"check_every":10},
"output":{"series":true,"checkpoints":[0.5,1.5],"front_direction":[1,0],"frames":{"fps":10,"width":320,"height":240,
"colour":"speed","velocity_vectors":true,"force_vectors":true,"view":"window","window":{"min":[0,0],"max":[10,10]},
"rotation":-30,"video":false}}}' '/output/frames/view=front' '/output/frames/front_width=20'
seed errors_duplicate_key '{"time":{"dt":1e-4,"dt":2e-4}}'
seed errors_overflow '{"time":{"dt":1e400}}'
seed errors_typo '{"particles":{"list":[]},"contact":{"particle_particle":{"kn_":1}}}'
seed errors_overlap '{"particles":{"list":[{"position":[0,0],"radius":1},{"position":[0.5,0],"radius":1}]},
"contact":{"particle_particle":{"kn":1e6,"ks":5e5,"mu":0.5,"restitution":0.5}},"time":{"dt":1e-4,"end":1}}'
seed errors_not_object '[1, 2, "three", null, true, {"a": [0.5e-3]}]'

# ---- run the program on two tiny scenes -------------------------------------------------------------
# 20 disks (one fixed) in a box whose walls record forces, water on, analyses on, frames (no video): a
# checkpoint with pair and wall histories and, from format 2 on, the observers' state blocks.
cat > "$work/box.json" <<'EOF'
{
  "name": "fuzz_seed_box",
  "gravity": [0, -9.81],
  "particles": {
    "list": [ { "position": [0.5, 0.2], "radius": 0.2, "fixed": true } ],
    "generator": {
      "region": { "min": [0.2, 0.15], "max": [3.8, 2.0] },
      "count": 19, "median_radius": 0.2, "sigma": 0.2, "min_radius": 0.15, "max_radius": 0.3, "seed": 7,
      "velocity": [0.5, 0]
    }
  },
  "geometry": { "walls": [
    { "name": "box", "points": [[0, 3], [0, 0], [4, 0], [4, 3]], "record_forces": true, "element_length": 0.5 }
  ] },
  "contact": {
    "particle_particle": { "kn": 9.0e6, "ks": 3.0e6, "mu": 0.3, "restitution": 0.2 },
    "particle_wall": { "kn": 9.0e6, "ks": 3.0e6, "mu": 0.3, "eta_n": 2.0e3, "eta_s": 1.0e3 }
  },
  "water": { "density": 1000, "drag_coefficients": [ { "below_radius": 0.2, "cd": 0.7 }, { "cd": 0.8 } ] },
  "time": { "dt": 2.5e-4, "end": 0.2, "output_interval": 0.02 },
  "analysis": { "bed": "box" },
  "output": { "checkpoints": [0.1], "frames": { "fps": 20, "width": 64, "height": 48, "video": false } }
}
EOF
# Three disks stacked on a fixed one, no walls, no frames: the smallest checkpoint with contacts.
cat > "$work/stack.json" <<'EOF'
{
  "name": "fuzz_seed_stack",
  "particles": { "list": [
    { "position": [0, 0], "radius": 0.5, "fixed": true },
    { "position": [0.05, 0.999], "radius": 0.5 },
    { "position": [0.1, 1.998], "radius": 0.5, "angular_velocity": 0.1 }
  ] },
  "contact": { "particle_particle": { "kn": 1.0e7, "ks": 5.0e6, "mu": 0.5, "restitution": 0.3 } },
  "time": { "dt": 1.0e-4, "end": 0.05, "output_interval": 0.01 },
  "output": { "checkpoints": [0.02] }
}
EOF
(cd "$work" && "$program" box.json -o box -q --cache cache && "$program" stack.json -o stack -q --cache cache)

# ---- fuzz_checkpoint --------------------------------------------------------------------------------
d=$corpus/fuzz_checkpoint
rm -rf "$d" && mkdir -p "$d"
cp "$work/box/checkpoints/final.ckpt" "$d/box_final.ckpt"
cp "$work/box/checkpoints/t0.1.ckpt" "$d/box_t0.1.ckpt"
cp "$work/stack/checkpoints/final.ckpt" "$d/stack_final.ckpt"
cp "$work/stack/checkpoints/t0.02.ckpt" "$d/stack_t0.02.ckpt"
# Altered copies of the small one. Layout from the start: u64 magic length, the magic, u32 format.
src=$d/stack_final.ckpt
n=$(size_of "$src")
magic_end=$((8 + $(u64 "$src" 0)))
: > "$d/cut_empty.ckpt"
cut_to "$src" "$d/cut_in_magic.ckpt" 12
cut_to "$src" "$d/cut_after_magic.ckpt" "$magic_end"
cut_to "$src" "$d/cut_after_format.ckpt" $((magic_end + 4))
cut_to "$src" "$d/cut_half.ckpt" $((n / 2))
cut_to "$src" "$d/cut_last_byte.ckpt" $((n - 1))
{ cat "$src"; printf '\0'; } > "$d/trailing_byte.ckpt"
cp "$src" "$d/format_0.ckpt" && poke "$d/format_0.ckpt" "$magic_end" '\000'
cp "$src" "$d/format_1.ckpt" && poke "$d/format_1.ckpt" "$magic_end" '\001'
cp "$src" "$d/format_255.ckpt" && poke "$d/format_255.ckpt" "$magic_end" '\377'
cp "$src" "$d/magic_changed.ckpt" && poke "$d/magic_changed.ckpt" 8 'D'
cp "$src" "$d/magic_length_huge.ckpt" && poke "$d/magic_length_huge.ckpt" 7 '\377'
cp "$src" "$d/byte_flipped_middle.ckpt" && poke "$d/byte_flipped_middle.ckpt" $((n / 2)) '\377'
cp "$src" "$d/last_count_huge.ckpt" && poke "$d/last_count_huge.ckpt" $((n - 2)) '\177'

# ---- fuzz_snapshots ---------------------------------------------------------------------------------
d=$corpus/fuzz_snapshots
rm -rf "$d" && mkdir -p "$d"
src=$d/box_snapshots.bin
cp "$work/box/snapshots.bin" "$src"
n=$(size_of "$src")
# Layout: str magic, str provenance, u64 wall elements, 32 bytes each; records; u8 0 + u64 frame count.
magic_end=$((8 + $(u64 "$src" 0)))
prov_end=$((magic_end + 8 + $(u64 "$src" "$magic_end")))
header_end=$((prov_end + 8 + 32 * $(u64 "$src" "$prov_end")))
: > "$d/cut_empty.bin"
cut_to "$src" "$d/cut_in_magic.bin" 20
cut_to "$src" "$d/cut_after_magic.bin" "$magic_end"
cut_to "$src" "$d/cut_in_walls.bin" $((prov_end + 8 + 40))
cut_to "$src" "$d/cut_after_header.bin" "$header_end"
{ head -c "$header_end" "$src"; printf '\0\0\0\0\0\0\0\0\0'; } > "$d/no_frames.bin"
cut_to "$src" "$d/cut_in_first_frame.bin" $((header_end + 30))
cut_to "$src" "$d/cut_half.bin" $((n / 2))
cut_to "$src" "$d/cut_no_end_record.bin" $((n - 9))
cut_to "$src" "$d/cut_in_end_record.bin" $((n - 4))
{ cat "$src"; printf '\001'; } > "$d/trailing_byte.bin"
cp "$src" "$d/end_count_wrong.bin" && poke "$d/end_count_wrong.bin" $((n - 8)) '\377'
cp "$src" "$d/older_format.bin" && poke "$d/older_format.bin" $((magic_end - 1)) '1'
cp "$src" "$d/bad_record_tag.bin" && poke "$d/bad_record_tag.bin" "$header_end" '\002'
cp "$src" "$d/wall_count_huge.bin" && poke "$d/wall_count_huge.bin" $((prov_end + 7)) '\001'

# ---- fuzz_state_files -------------------------------------------------------------------------------
# The first byte chooses the reader: '0' (even) the state CSV, '1' (odd) the LAMMPS dump.
d=$corpus/fuzz_state_files
rm -rf "$d" && mkdir -p "$d"
"$program" export csv "$work/stack" -o "$work/stack.csv" > /dev/null
{ printf '0'; cat "$work/stack.csv"; } > "$d/csv_exported"
state() { { printf '%s' "$1"; printf '%s\n' "$3"; } > "$d/$2"; }
state 0 csv_reordered '# the columns in another order, and one more
fixed,omega,vy,vx,r,y,x,id,colour
0,0,0,0,0.5,1,0,3,red
1,0,0,0,0.5,0,0,1,blue'
state 0 csv_errors 'id,x,y,r,vx,vy,omega,fixed
0,1e400,0,0.5,0,0,0,0
0,0,0,-1,0,0,0,2'
dump='ITEM: TIMESTEP
12000
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS pp ff pp
0 10
0 5
-0.5 0.5
ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz
1 1 0.5 0.5 0 0.5 0 0 0 0 0 0
3 2 1.5 0.5 0 0.5 0.1 -0.2 0 0 0 0.3
2 3 2.5 0.5 0 0.5 0 0 0 0 0 0'
state 1 dump_three "$dump"
state 1 dump_two_snapshots "$dump
$dump"
state 1 dump_minimal_columns 'ITEM: NUMBER OF ATOMS
1
ITEM: ATOMS id type x y radius
7 1 0 0 0.01'
state 1 dump_triclinic_short 'ITEM: BOX BOUNDS xy xz yz pp pp pp
0 1 0
ITEM: NUMBER OF ATOMS
2
ITEM: ATOMS id x y radius'

for h in fuzz_scene_loader fuzz_checkpoint fuzz_snapshots fuzz_state_files; do
  echo "$h: $(ls "$corpus/$h" | wc -l) seeds, $(du -sk "$corpus/$h" | cut -f1) kB"
done
