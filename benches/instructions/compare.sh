#!/usr/bin/env bash
# Instructions per FMI call of two builds of the FMI 2.0 binary, counted by valgrind's
# callgrind (driver.c): a comparison that holds on a busy machine, where timings do not.
#
#   benches/instructions/compare.sh OLD_REV [NEW_REV]     (NEW_REV: the working tree)
#
# Each revision's library is built in release (a revision other than the working tree in a
# temporary git worktree, with its own target directory); its GUID and Real outputs are read
# from its committed modelDescription/modelDescription.xml. Each count is taken at N and 2N
# calls and differenced, so that instantiation and set-up drop out. Needs valgrind, gcc,
# python3.
set -euo pipefail
cd "$(dirname "$0")/../.."
old=${1:?usage: compare.sh OLD_REV [NEW_REV]}
new=${2:-}
work=$(mktemp -d)
trap 'for t in "$work"/tree-*; do [ -d "$t" ] && git worktree remove --force "$t"; done; rm -rf "$work"' EXIT

gcc -O2 -Wall -Wextra -Werror -o "$work/driver" benches/instructions/driver.c -ldl

# build REV NAME: prints "LIBRARY GUID VRS" for REV (empty: the working tree).
build() {
    local rev=$1 tree=. target
    if [ -n "$rev" ]; then
        tree="$work/tree-$2"
        git worktree add -q --detach "$tree" "$rev"
    fi
    target="$work/target-$2"
    (cd "$tree" && CARGO_TARGET_DIR="$target" cargo build -q --release --lib)
    python3 - "$tree/modelDescription/modelDescription.xml" "$target/release/libraildrive.so" <<'PY'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
vrs = [v.get("valueReference") for v in root.iter("ScalarVariable")
       if v.get("causality") == "output" and v.find("Real") is not None]
print(sys.argv[2], root.get("guid"), ",".join(vrs))
PY
}

# count LIBRARY GUID VRS WHAT N FUNCTION...: instructions inside FUNCTIONs over N calls.
count() {
    local lib=$1 guid=$2 vrs=$3 what=$4 n=$5
    shift 5
    local toggles=()
    for f in "$@"; do toggles+=("--toggle-collect=$f"); done
    valgrind --tool=callgrind "${toggles[@]}" --callgrind-out-file=/dev/null \
        "$work/driver" "$lib" "$guid" "$what" "$n" "$vrs" 2>&1 >/dev/null |
        sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}

per_call() {
    local a b
    a=$(count "$1" "$2" "$3" "$4" "$5" "${@:6}")
    b=$(count "$1" "$2" "$3" "$4" $(($5 * 2)) "${@:6}")
    echo $(((b - a) / $5))
}

read -r old_lib old_guid old_vrs < <(build "$old" old)
read -r new_lib new_guid new_vrs < <(build "$new" new)
printf '%-66s %12s %12s\n' "instructions per call" "${old:0:10}" "${new:-working tree}"
rows=(
    "loop 30000 fmi2DoStep fmi2GetReal|fmi2DoStep (1 ms) + fmi2GetReal (all Real outputs), paper case 30-60 s"
    "get 2000 fmi2GetFMUstate|fmi2GetFMUstate (into an existing state)"
    "set 2000 fmi2SetFMUstate|fmi2SetFMUstate"
    "serialize 200 fmi2SerializeFMUstate|fmi2SerializeFMUstate"
    "deserialize 200 fmi2DeSerializeFMUstate fmi2FreeFMUstate|fmi2DeSerializeFMUstate + fmi2FreeFMUstate"
)
for row in "${rows[@]}"; do
    read -r -a args <<< "${row%%|*}"
    printf '%-66s %12s %12s\n' "${row#*|}" \
        "$(per_call "$old_lib" "$old_guid" "$old_vrs" "${args[@]}")" \
        "$(per_call "$new_lib" "$new_guid" "$new_vrs" "${args[@]}")"
done
