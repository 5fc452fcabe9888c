#!/usr/bin/env bash
# The floating-point guards of bake/aa can fail (fp_environment.hpp): a translation unit that
# includes the number types does not compile with -ffast-math (or -Ofast, or the unsafe-math
# flags one by one), and on a CPU with FMA the contraction check reports a build with
# -ffp-contract=fast. Usage: fp_guard_test.sh CXX SOURCE_DIR WORK_DIR (the test's own folder,
# emptied first: nothing else writes there).
set -u
cxx=$1 src=$2 work=$3
[[ -n $work ]] || { echo "fp_guard_test.sh: no work folder"; exit 2; }
rm -rf "$work" && mkdir -p "$work"
printf '#include "aa/aa.hpp"\nint main() { return aa::Interval(1.0).lo() == 1.0 ? 0 : 1; }\n' > "$work/uses_aa.cpp"
failures=0
for flag in -ffast-math -Ofast -funsafe-math-optimizations -fassociative-math -freciprocal-math -ffinite-math-only; do
  extra=""
  [[ $flag == -fassociative-math ]] && extra="-fno-signed-zeros -fno-trapping-math"
  if "$cxx" -std=c++20 $flag $extra -I"$src/bake" -c "$work/uses_aa.cpp" -o "$work/uses_aa.o" 2> "$work/err.txt"; then
    echo "FAIL: a translation unit including aa/aa.hpp compiled with $flag"
    failures=$((failures + 1))
  elif ! grep -q "bake/aa:" "$work/err.txt"; then
    echo "FAIL: $flag was refused, but not by the bake/aa guard:"; cat "$work/err.txt"
    failures=$((failures + 1))
  else
    echo "ok: $flag refused: $(grep -o 'bake/aa:[^"]*' "$work/err.txt" | head -1)"
  fi
done
# Without any of them it compiles.
if ! "$cxx" -std=c++20 -O2 -ffp-contract=off -I"$src/bake" -c "$work/uses_aa.cpp" -o "$work/uses_aa.o"; then
  echo "FAIL: the plain build of a translation unit including aa/aa.hpp failed"; failures=$((failures + 1))
fi
# Contraction: the check itself, built with contraction on FMA hardware, must report it.
if grep -qw fma /proc/cpuinfo; then
  if "$cxx" -std=c++20 -O2 -mfma -ffp-contract=fast -I"$src/bake" "$src/bake/aa/fp_environment.cpp" \
       "$src/bake/aa/tools/aa_fp_check.cpp" -o "$work/fp_check_contracting"; then
    if "$work/fp_check_contracting" 2> /dev/null; then
      echo "FAIL: aa_fp_check did not detect -ffp-contract=fast -mfma"; failures=$((failures + 1))
    else
      echo "ok: aa_fp_check detects -ffp-contract=fast -mfma"
    fi
  else
    echo "FAIL: could not build the contracting check"; failures=$((failures + 1))
  fi
  "$cxx" -std=c++20 -O2 -mfma -ffp-contract=off -I"$src/bake" "$src/bake/aa/fp_environment.cpp" \
    "$src/bake/aa/tools/aa_fp_check.cpp" -o "$work/fp_check_plain" && "$work/fp_check_plain" ||
    { echo "FAIL: aa_fp_check reports contraction with -ffp-contract=off"; failures=$((failures + 1)); }
else
  echo "note: this CPU has no FMA, so no contraction can happen here; the detection was not exercised"
fi
[[ $failures -eq 0 ]] && echo "fp guard: all checks passed" || echo "fp guard: $failures failure(s)"
exit $((failures > 0))
