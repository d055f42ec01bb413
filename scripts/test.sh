#!/usr/bin/env bash
# The whole test suite of RailDrive, as CI runs it (.ci/run). Installs what it needs when it
# is missing: libclang (bindgen, for the fmi-sys typedefs the ABI test and the fmi importer
# use) and the Python environment .venv (fmpy, pytest, ...). Then: builds and runs the FMU
# (fmu-build), runs the Rust tests, checks the package, validates and simulates it with fmpy,
# and runs the Python test suites against it.
set -euo pipefail
cd "$(dirname "$0")/.."

step() { printf '\n==> %s\n' "$*"; }
sudo_if_needed() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

if ! ldconfig -p | grep -qE 'libclang(-[0-9.]+)?\.so'; then
    step "installing libclang (for bindgen)"
    sudo_if_needed apt-get update -qq
    sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libclang-dev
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

step "cargo run --release -p fmu-build"
cargo run --release -p fmu-build

step "cargo test --workspace --release"
cargo test --workspace --release

step "cargo bench (test mode: every benchmark runs once)"
cargo bench --workspace -- --test

checker=../shared/tools/check_fmu_package.py
step "check_fmu_package.py"
[ -f "$checker" ] || { echo "missing $checker (shared/ must sit beside the repository)" >&2; exit 1; }
.venv/bin/python "$checker" "$RAILDRIVE_FMU"

step "fmpy validate"
.venv/bin/fmpy validate "$RAILDRIVE_FMU"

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
