#!/usr/bin/env bash
# The whole test suite of RailDrive, as CI runs it (.ci/run). Installs what it needs when it
# is missing: libclang (bindgen, for the fmi-sys typedefs the ABI test and the fmi importer
# use), the Python environment .venv (fmpy, pytest, ...), valgrind and cargo-fuzz. Then: builds
# and runs the FMU (fmu-build), runs the Rust tests and the panic probe, checks the binary's
# memory under valgrind, fuzzes its C boundary for a bounded time, checks the package,
# validates and simulates it with fmpy, and runs the Python test suites against it.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }
sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
apt_install() {
    sudo_if_needed apt-get update -qq
    sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$@"
}

if ! ldconfig -p | grep -qE 'libclang(-[0-9.]+)?\.so'; then
    step "installing libclang (for bindgen)"
    apt_install libclang-dev
fi

requirements=(-r validation/requirements.txt -r studies/requirements.txt)
if [ ! -x .venv/bin/python ]; then
    step "creating .venv"
    python3 -m venv .venv
fi
step "Python packages (${requirements[*]})"
.venv/bin/python -m pip install -q --disable-pip-version-check "${requirements[@]}"

target=$(cargo metadata --format-version 1 --no-deps |
    .venv/bin/python -c 'import json, sys; print(json.load(sys.stdin)["target_directory"])')
export RAILDRIVE_FMU="$target/fmu/RailDrive.fmu"
export RAILDRIVE_FMU3="$target/fmu/fmi3/RailDrive.fmu"
export RAILVEHICLE_FMU="$target/fmu/RailVehicle.fmu"
export RAILVEHICLE_FMU3="$target/fmu/fmi3/RailVehicle.fmu"

step "cargo run --release -p fmu-build"
cargo run --release -p fmu-build

step "cargo test --workspace --release"
cargo test --workspace --release

step "cargo clippy --workspace --all-targets -- -D warnings"
cargo clippy --workspace --all-targets --release -- -D warnings

step "cargo bench (test mode: every benchmark runs once)"
cargo bench --workspace -- --test

step "cargo test --release --features panic-probe --test fmi_panic"
cargo test --release --features panic-probe --test fmi_panic

# Memory: the FMU binary's life cycles, FMI 2.0 and 3.0, co-simulation and model exchange,
# under valgrind's memcheck (errors,
# and definite, indirect or possible leaks fail; what stays reachable is the loader's and the
# pointer registries' empty roots), then 10,000 cycles natively with the resident set measured.
if ! command -v valgrind > /dev/null; then
    step "installing valgrind"
    apt_install valgrind
fi
step "memcheck: valgrind over FMI 2.0 and 3.0 instantiate / step / FMU state / reset / free cycles, co-simulation and model exchange"
memdir=$(mktemp -d)
# The binary (both versions' exports) with the FMI 2.0 GUID and the FMI 3.0 token.
read -r guid token < <(.venv/bin/python - "$RAILDRIVE_FMU" "$RAILDRIVE_FMU3" "$memdir" <<'PY'
import re, sys, zipfile
with zipfile.ZipFile(sys.argv[1]) as fmu, zipfile.ZipFile(sys.argv[2]) as fmu3:
    fmu.extract("binaries/linux64/RailDrive.so", sys.argv[3])
    guid = re.search(r'guid="([^"]+)"', fmu.read("modelDescription.xml").decode()).group(1)
    md3 = fmu3.read("modelDescription.xml").decode()
    print(guid, re.search(r'instantiationToken="([^"]+)"', md3).group(1))
PY
)
so="$memdir/binaries/linux64/RailDrive.so"
gcc -O1 -g -Wall -Wextra -Werror -o "$memdir/memcheck_driver" tests/memcheck_driver.c -ldl
valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect,possible \
    "$memdir/memcheck_driver" "$so" "$guid" "$token" 200
step "resident memory over 10,000 cycles of each version (growth at most 1024 kB)"
"$memdir/memcheck_driver" "$so" "$guid" "$token" 10000 1024
# RailVehicle: its binary, GUID, token and the value references the driver sets and reads.
read -r guid token vrs < <(.venv/bin/python - "$RAILVEHICLE_FMU" "$RAILVEHICLE_FMU3" "$memdir" <<'PY'
import sys, zipfile
import xml.etree.ElementTree as ET
with zipfile.ZipFile(sys.argv[1]) as fmu, zipfile.ZipFile(sys.argv[2]) as fmu3:
    fmu.extract("binaries/linux64/RailVehicle.so", sys.argv[3])
    md = ET.fromstring(fmu.read("modelDescription.xml"))
    md3 = ET.fromstring(fmu3.read("modelDescription.xml"))
    vr = {v.get("name"): v.get("valueReference") for v in md.iter("ScalarVariable")}
    reals = [v.get("valueReference") for v in md.iter("ScalarVariable")
             if v.get("causality") == "output" and v.find("Real") is not None]
    vrs = ",".join([vr["track"], vr["kv"], vr["motor.a"], *reals])
    print(md.get("guid"), md3.get("instantiationToken"), vrs)
PY
)
vehicle=(--vehicle validation/tracks/drop_left.csv "$vrs" "$memdir/binaries/linux64/RailVehicle.so" "$guid" "$token")
step "memcheck: valgrind over RailVehicle's FMI 2.0 and 3.0 co-simulation cycles through lift-offs"
valgrind --tool=memcheck --error-exitcode=1 --leak-check=full \
    --errors-for-leak-kinds=definite,indirect,possible "$memdir/memcheck_driver" "${vehicle[@]}" 30
step "resident memory over 1,000 RailVehicle cycles of each version (growth at most 1024 kB)"
"$memdir/memcheck_driver" "${vehicle[@]}" 1000 1024
rm -rf "$memdir"

# Fuzzing (fuzz/, README "Robustness"): cargo-fuzz on the stable toolchain, whose nightly
# flags RUSTC_BOOTSTRAP=1 allows; address sanitizer on; 60 s per target; a finding fails.
if ! command -v cargo-fuzz > /dev/null; then
    step "installing cargo-fuzz"
    cargo install cargo-fuzz --locked
fi
fuzzwork=$(mktemp -d)
for t in deserialize_state call_sequence; do
    step "cargo fuzz run $t (60 s)"
    mkdir -p "$fuzzwork/$t"
    (cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run "$t" "$fuzzwork/$t" "corpus/$t" -- \
        -max_total_time=60 -timeout=60 -print_final_stats=1)
done
rm -rf "$fuzzwork"

# The package checker lives outside the repository (../shared/tools, beside the checkout); a
# clone without it skips this step with a visible notice, everything else still runs.
checker=../shared/tools/check_fmu_package.py

# The FMI 3.0 archives with the same checker. Two of its FMI 3.0 checks read fmpy's attributes
# under FMI 3.0's spelling (canGetAndSetFMUState, canSerializeFMUState: fmpy stores them as
# canGetAndSetFMUstate / canSerializeFMUstate), so they report every FMI 3.0 FMU; and it wants
# no fmi3 symbols beyond those of the interfaces the description declares (co-simulation and
# model exchange), while fmpy 0.3.32 loads every fmi3* function, fmi3ActivateModelPartition of
# Scheduled Execution too (the FMUs export it, refusing). Those findings are listed and checked
# here with fmpy instead; any other finding fails.
check_fmi3_package() {
    local out unexplained
    out=$(.venv/bin/python "$checker" "$1" || true)
    printf '%s\n' "$out"
    unexplained=$(printf '%s\n' "$out" | grep -v -e '^CoSimulation canGetAndSetFMUState is not true$' \
        -e '^CoSimulation canSerializeFMUState is not true$' \
        -e '^the binary exports 1 other symbols: fmi3ActivateModelPartition$' -e ' problems$' \
        -e '^the FMU package follows its specification$' || true)
    if [ -n "$unexplained" ]; then
        echo "check_fmu_package.py found problems in $1:"; echo "$unexplained"; exit 1
    fi
    .venv/bin/python - "$1" <<'PY'
import sys
from fmpy import read_model_description
md = read_model_description(sys.argv[1])
for i in (md.coSimulation, md.modelExchange):
    assert i.canGetAndSetFMUstate and i.canSerializeFMUstate, "FMU state flags"
print("checked with fmpy: canGetAndSetFMUState and canSerializeFMUState are true (CS and ME)")
PY
}

if [ -f "$checker" ]; then
    for fmu in "$RAILDRIVE_FMU" "$RAILVEHICLE_FMU"; do
        step "check_fmu_package.py $fmu"
        .venv/bin/python "$checker" "$fmu"
    done
    for fmu in "$RAILDRIVE_FMU3" "$RAILVEHICLE_FMU3"; do
        step "check_fmu_package.py (FMI 3.0 archive) $fmu"
        check_fmi3_package "$fmu"
    done
else
    step "check_fmu_package.py: SKIPPED ($checker not present: ../shared/tools must sit beside the repository to run it)"
fi

step "fmpy validate"
.venv/bin/fmpy validate "$RAILDRIVE_FMU"
.venv/bin/fmpy validate "$RAILDRIVE_FMU3"
.venv/bin/fmpy validate "$RAILVEHICLE_FMU"
.venv/bin/fmpy validate "$RAILVEHICLE_FMU3"

step "fmpy simulate (the default experiment)"
csv=$(mktemp --suffix=.csv)
.venv/bin/fmpy simulate "$RAILDRIVE_FMU" --output-variables M12 M13 slips_2 --output-file "$csv"
.venv/bin/python - "$csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
last = rows[-1]
assert abs(float(last["time"]) - 60.0) < 1e-9, last
assert int(float(last["slips_2"])) >= 1, "the rigid axle slips in the paper case"
print(f"{len(rows)} rows to t = {last['time']} s, slips_2 = {last['slips_2']}")
PY
rm -f "$csv"

for suite in validation studies; do
    step "pytest $suite"
    .venv/bin/python -m pytest "$suite" -q
done
step "all tests passed"
