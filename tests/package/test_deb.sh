#!/bin/bash
# The Debian package end to end: cpack builds snakesim_VERSION_amd64.deb from the build tree (the package
# target's configuration, cmake/package.cmake) into a temporary directory; its control fields and contents
# are checked; dpkg -x installs it into a temporary root; and from a directory outside the checkout, with
# that root's paths only, it runs
#   snakesim --version
#   snakesim run case1_sine --duration 1          (the scenario read from ROOT/usr/share/snakesim/assets)
#   snakesim gui                                   (no display: the headless fallback)
#   python3 -c "import snakesim; snakesim.run('case1_sine', duration=1)"   (the module of ROOT)
#   tests/package/test_deb.sh BUILD_DIR [PYTHON]
# A missing packaging tool (help2man, dpkg-shlibdeps) fails naming its package; exit 77 (skip) only under
# SNAKESIM_ALLOW_MISSING_PACKAGES=1.
set -uo pipefail
build=$(readlink -f "$1") python=${2:-/usr/bin/python3}
work=$(mktemp -d /tmp/snakesim-deb.XXXXXX)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for t in help2man:help2man dpkg-shlibdeps:dpkg-dev dpkg-deb:dpkg; do
  if ! command -v "${t%%:*}" > /dev/null; then
    msg="${t%%:*} is missing: install the Debian package '${t##*:}' (apt-get install ${t##*:})"
    [[ ${SNAKESIM_ALLOW_MISSING_PACKAGES:-} == 1 ]] && { echo "SKIP: $msg"; exit 77; }
    fail "$msg (SNAKESIM_ALLOW_MISSING_PACKAGES=1 skips instead)"
  fi
done
start=$SECONDS
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/out") > "$work/cpack.log" 2>&1 ||
  { cat "$work/cpack.log"; fail "cpack did not build the package"; }
built=$SECONDS
deb=$(ls "$work"/out/snakesim_*_amd64.deb 2> /dev/null | head -1)
[[ -f $deb ]] || { cat "$work/cpack.log"; fail "no snakesim_*_amd64.deb in $work/out"; }
version=$(dpkg-deb -f "$deb" Version)
[[ $(basename "$deb") == "snakesim_${version}_amd64.deb" ]] || fail "$(basename "$deb") is not snakesim_${version}_amd64.deb"
echo "package: $(basename "$deb"), $(($(stat -c %s "$deb") / 1024)) KB, built in $((built - start)) s"
dpkg-deb -f "$deb" Package Version Architecture Depends Recommends
depends=$(dpkg-deb -f "$deb" Depends)
for d in libbox2d libglfw3 libosmesa6 libhdf5 libcairo2 python3-numpy; do
  [[ $depends == *"$d"* ]] || fail "Depends lacks $d: $depends"
done
dpkg-deb -c "$deb" > "$work/contents"
for f in ./usr/bin/snakesim ./usr/share/snakesim/assets/scenarios/paper/case1_sine.json \
  ./usr/share/snakesim/assets/report/reproduce.md ./usr/share/snakesim/assets/fonts/DejaVuSans.ttf \
  ./usr/lib/python3/dist-packages/snakesim/__init__.py ./usr/lib/python3/dist-packages/snakesim/py.typed \
  ./usr/lib/python3/dist-packages/snakesim/_snakesim.pyi ./usr/share/man/man1/snakesim.1.gz \
  ./usr/share/applications/snakesim.desktop ./usr/share/icons/hicolor/scalable/apps/snakesim.svg \
  ./usr/share/doc/snakesim/CHANGELOG.md; do
  grep -q " $f\$" "$work/contents" || fail "the package lacks $f"
done
grep -q " ./usr/lib/python3/dist-packages/snakesim/_snakesim.cpython-.*\.so\$" "$work/contents" ||
  fail "the package lacks the C++ module _snakesim"

root=$work/root
dpkg -x "$deb" "$root" || fail "dpkg -x"
elsewhere=$work/elsewhere
mkdir -p "$elsewhere" "$work/home"
cd "$elsewhere" || exit 1
# Only the root's paths: no SNAKESIM_ASSETS, no PYTHONPATH but the root's, no DISPLAY.
run() { env -i PATH="$root/usr/bin:/usr/bin:/bin" HOME="$work/home" LANG=C.UTF-8 "$@"; }
out=$(run snakesim --version) || fail "snakesim --version"
[[ $out == "snakesim $version"* ]] || fail "--version printed '$out', expected snakesim $version…"
echo "$out"
run snakesim run case1_sine --duration 1 --out run1 > run1.log 2>&1 || { cat run1.log; fail "snakesim run"; }
cat run1.log
grep -q "\"source\": \"$root/usr/share/snakesim/assets/scenarios/paper/case1_sine.json\"" run1/metrics.json ||
  fail "run read its scenario from elsewhere than $root/usr/share/snakesim/assets: $(grep source run1/metrics.json)"
grep -q "\"snakesim_version\": \"$version" run1/metrics.json || fail "metrics.json lacks snakesim_version $version"
run snakesim gui > gui.log 2>&1 || { cat gui.log; fail "snakesim gui without a display"; }
cat gui.log
grep -q "no display" gui.log && grep -q "running the default scenario headless" gui.log ||
  fail "snakesim gui did not fall back to the headless default scenario"
grep -q "\"source\": \"$root/usr/share/snakesim/assets/scenarios/default.json\"" out/metrics.json ||
  fail "the headless default read its scenario from elsewhere: $(grep source out/metrics.json)"
rm -rf out
py=$(run PYTHONPATH="$root/usr/lib/python3/dist-packages" "$python" -c "
import snakesim
m = snakesim.run('case1_sine', duration=1)
print(snakesim.__file__); print(m['source']); print(snakesim.__version__)") || fail "python3 -c 'import snakesim; ...'"
echo "$py"
[[ $(sed -n 1p <<< "$py") == "$root/usr/lib/python3/dist-packages/snakesim/__init__.py" ]] || fail "imported another snakesim"
[[ $(sed -n 2p <<< "$py") == "$root/usr/share/snakesim/assets/scenarios/paper/case1_sine.json" ]] ||
  fail "Python read its scenario from elsewhere than the root"
[[ $(sed -n 3p <<< "$py") == "$version" ]] || fail "snakesim.__version__ is not $version"
zcat "$root/usr/share/man/man1/snakesim.1.gz" > "$work/snakesim.1" || fail "the man page is not gzip"
for c in run sweep atlas reproduce merge; do
  grep -q "^\.SS snakesim $c\$" "$work/snakesim.1" || fail "the man page lacks the command $c"
done
grep -q "^Exec=snakesim gui" "$root/usr/share/applications/snakesim.desktop" || fail "the .desktop entry's Exec"
echo "package test: passed in $((SECONDS - start)) s"
