#!/usr/bin/env bash
# Mutation fuzzing of the CLI readers (.msh .stl .off .ply ...) through the real program.
# The readers are compiled into the hexblocks executable only (cli/CMakeLists.txt builds no
# library of them), so each case is one run of the binary on a mutated seed file.
#
#   fuzz/fuzz_cli_inputs.sh HEXBLOCKS [CASES] [WORK_DIR]
#     HEXBLOCKS  the hexblocks binary. An ASan build finds more on .msh inputs, but cannot load
#                TetGen (dlopen with RTLD_DEEPBIND aborts under ASan), so surface inputs
#                (.stl .off .ply) need a non-sanitizer build; such runs are counted as "not
#                runnable", not as crashes. HB_FUZZ_SEEDS=dir restricts the seeds.
#     CASES      number of mutated inputs (default 100)
#     WORK_DIR   where cases, logs and crashing inputs go (default: a fresh mktemp -d)
#   Environment: HB_FUZZ_SEED (mutator seed, default: the time), HB_FUZZ_TIMEOUT (seconds per
#   case, default 60), HB_FUZZ_SEEDS (seed directory, default fuzz/corpus/cli),
#   HB_FUZZ_FAIL_ON_HANG=1 to count time-outs as failures.
#
# Mutations (python3, reproducible from the seed): truncation, byte flips, random garbage
# inserted or appended, a number replaced by an extreme one (nan, inf, -1, 1e308, 2^63, ...) or
# nudged (the file still parses: a moved node, an index off by one),
# lines duplicated, deleted or swapped, a pure-garbage file.
# A case FAILS when the program dies by a signal (exit status >= 128: SIGSEGV, SIGABRT from an
# assert or, with ASAN_OPTIONS=abort_on_error=1 set here, from a sanitizer report). Exit 0..3 is
# a handled outcome (0 ok, 1 input/engine error, 2 command line, 3 stage not implemented);
# time-outs (exit 124) are listed as hangs. Failing inputs are kept in WORK_DIR/crashes/.
# Exit status: 0 no crash, 1 at least one crash (or hang with HB_FUZZ_FAIL_ON_HANG=1), 2 usage.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-}
cases=${2:-100}
work=${3:-$(mktemp -d /tmp/hb_fuzz_cli.XXXXXX)}
seeds=${HB_FUZZ_SEEDS:-$here/corpus/cli}
seed=${HB_FUZZ_SEED:-$(date +%s)}
per_case=${HB_FUZZ_TIMEOUT:-60}
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "usage: $0 HEXBLOCKS [CASES] [WORK_DIR]  (HEXBLOCKS: the hexblocks binary)" >&2
  exit 2
fi
command -v python3 > /dev/null || { echo "$0: python3 is needed" >&2; exit 2; }
mkdir -p "$work/cases" "$work/crashes" "$work/out"
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:abort_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"

# Writes the mutated cases and a manifest "file<TAB>seed file<TAB>mutation".
python3 - "$seeds" "$work/cases" "$cases" "$seed" > "$work/manifest.tsv" <<'PY'
import os, random, re, sys
seeds_dir, out, n, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
rng = random.Random(seed)
seeds = sorted(f for f in os.listdir(seeds_dir) if not f.startswith("."))
EXTREME = [b"nan", b"inf", b"-inf", b"-1", b"0", b"1e308", b"-1e308", b"1e-320", b"9223372036854775808",
           b"4294967296", b"2147483647", b"99999999999999999999", b"-0", b"1e", b"0x10", b""]
NUM = re.compile(rb"-?\d+(\.\d*)?([eE][-+]?\d+)?")
def mutate(data):
    kind = rng.choice(["truncate", "flip", "insert", "append", "number", "number", "perturb", "perturb", "lines", "garbage"])
    if kind == "perturb":  # a coordinate or index nudged: the file still parses, the mesh changes
        nums = list(NUM.finditer(data))
        if nums:
            m = rng.choice(nums)
            tok = m.group(0)
            if b"." in tok or b"e" in tok.lower():
                new = repr(float(tok) * rng.choice([0.0, 0.5, 1.0 + 1e-9, 1.5, -1.0, 1e6])).encode()
            else:
                new = str(int(tok) + rng.choice([-2, -1, 1, 2])).encode()
            return kind, data[:m.start()] + new + data[m.end():]
    if kind == "truncate" and data:
        return kind, data[:rng.randrange(len(data))]
    if kind == "flip" and data:
        b = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(len(b))] ^= 1 << rng.randrange(8)
        return kind, bytes(b)
    if kind in ("insert", "append"):
        junk = bytes(rng.randrange(256) for _ in range(rng.randint(1, 64)))
        at = len(data) if kind == "append" else rng.randrange(len(data) + 1)
        return kind, data[:at] + junk + data[at:]
    if kind == "number":
        nums = list(NUM.finditer(data))
        if nums:
            out = data
            for m in sorted(rng.sample(nums, min(len(nums), rng.randint(1, 3))), key=lambda m: -m.start()):
                out = out[:m.start()] + rng.choice(EXTREME) + out[m.end():]
            return kind, out
    if kind == "lines":
        lines = data.split(b"\n")
        if len(lines) > 2:
            i, j = rng.randrange(len(lines)), rng.randrange(len(lines))
            op = rng.choice(["dup", "del", "swap"])
            if op == "dup": lines.insert(i, lines[j])
            elif op == "del": del lines[i]
            else: lines[i], lines[j] = lines[j], lines[i]
            return "lines-" + op, b"\n".join(lines)
    return "garbage", bytes(rng.randrange(256) for _ in range(rng.randint(0, 512)))
for i in range(n):
    s = seeds[i % len(seeds)]
    with open(os.path.join(seeds_dir, s), "rb") as f:
        data = f.read()
    kind, m = mutate(data)
    if rng.random() < 0.3:  # stack a second mutation now and then
        k2, m = mutate(m)
        kind += "+" + k2
    name = "case%05d_%s" % (i, s)
    with open(os.path.join(out, name), "wb") as f:
        f.write(m)
    print("%s\t%s\t%s" % (name, s, kind))
PY

crashes=0; hangs=0; handled=0; unsupported=0
declare -A codes=()
while IFS=$'\t' read -r name from kind; do
  f=$work/cases/$name
  timeout "$per_case" "$bin" --quiet --stage graph --iterations 5 --threads 1 --tets 500 \
      -o "$work/out/run" "$f" > "$work/out/last.log" 2>&1
  rc=$?
  codes[$rc]=$(( ${codes[$rc]:-0} + 1 ))
  if [ "$rc" -eq 124 ]; then
    hangs=$((hangs + 1))
    cp "$f" "$work/crashes/hang_$name"
    echo "HANG  $name (from $from, $kind): no exit within ${per_case}s"
  elif [ "$rc" -ge 128 ] && grep -q 'RTLD_DEEPBIND flag which is incompatible with sanitizer' "$work/out/last.log"; then
    # an ASan build of the CLI cannot load TetGen (dlopen RTLD_DEEPBIND): surface inputs cannot
    # run there at all; not a finding about the input
    unsupported=$((unsupported + 1))
  elif [ "$rc" -ge 128 ]; then
    crashes=$((crashes + 1))
    cp "$f" "$work/crashes/$name"
    cp "$work/out/last.log" "$work/crashes/$name.log"
    echo "CRASH $name (from $from, $kind): exit $rc (signal $((rc - 128)))"
    tail -n 25 "$work/out/last.log" | sed 's/^/      /'
  else
    handled=$((handled + 1))
  fi
  rm -f "$work"/out/run*
done < "$work/manifest.tsv"

summary=""
for c in $(printf '%s\n' "${!codes[@]}" | sort -n); do summary+=" exit$c=${codes[$c]}"; done
echo "fuzz_cli_inputs: $cases cases (seed $seed) from $(ls "$seeds" | wc -l) seeds: $handled handled," \
     "$crashes crashes, $hangs hangs, $unsupported not runnable (ASan + TetGen RTLD_DEEPBIND);$summary; work dir $work"
[ "$crashes" -eq 0 ] || exit 1
[ "$hangs" -eq 0 ] || [ "${HB_FUZZ_FAIL_ON_HANG:-0}" != 1 ] || exit 1
exit 0
