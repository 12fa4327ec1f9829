#!/usr/bin/env bash
# valgrind memcheck over N (default 2000) instantiate / initialize / step /
# snapshot / serialize / free cycles of each unit (RocketGuidance, RocketPlant),
# through the FMI 2.0 functions (scripts/valgrind/cycles.c, on the official 2.0
# headers) and the FMI 3.0 ones (fmu/guidance/tests/c/cases3.c's cycles mode,
# on the 3.0 headers: configuration mode, the aerodynamic table as arrays,
# output derivatives and refused calls among them).
# Fails on any invalid access and on any definite or indirect leak.
set -euo pipefail
cd "$(dirname "$0")/.."
n="${1:-2000}"
cargo build --release --quiet --package rocket-guidance-fmu --package rocket-plant-fmu --lib
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/resources"
cp data/aero.csv data/mass.csv "$work/resources/"
cc -std=c11 -O1 -g -Wall -Werror -I third_party/fmi2-headers scripts/valgrind/cycles.c -ldl -o "$work/cycles"
cc -std=c11 -O1 -g -Wall -Werror -I third_party/fmi3-headers fmu/guidance/tests/c/cases3.c -ldl -o "$work/cases3"
memcheck() {
    valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect \
        --errors-for-leak-kinds=definite,indirect --error-exitcode=3 --log-file="$1" "${@:2}"
    grep -E "ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|in use at exit" "$1" | sed 's/^==[0-9]*== /    /'
}
for unit in rocket_guidance_fmu:RocketGuidance rocket_plant_fmu:RocketPlant; do
    lib="${unit%%:*}"; id="${unit##*:}"
    guid="$(grep -o 'guid="[^"]*"' "modelDescription/$id.xml" | cut -d'"' -f2)"
    echo "$id, FMI 2.0:"
    memcheck "$work/vg-$id.log" "$work/cycles" "target/release/lib$lib.so" "$guid" "file://$work/resources" "$n"
    echo "$id, FMI 3.0:"
    plant=""; [ "$id" = RocketPlant ] && plant=plant
    memcheck "$work/vg3-$id.log" "$work/cases3" "target/release/lib$lib.so" "$guid" "$work/resources/" cycles "$n" $plant
done
