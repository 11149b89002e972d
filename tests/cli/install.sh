#!/usr/bin/env bash
# A staged install (cmake --install with DESTDIR, as `make install DESTDIR=…` runs it) holds the
# binary, the example specs, the schemas, the documentation, the bash completion and (with
# help2man) the man page; the installed binary runs an example spec outside the checkout.
#
#   tests/cli/install.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1 work=$2
rm -rf "$work"
mkdir -p "$work/elsewhere"
DESTDIR="$work/stage" cmake --install "$build" --prefix /usr/local >"$work/install.log"
root=$work/stage/usr/local
status=0
for f in bin/magpend share/magpend/experiments/fig04a.yaml share/magpend/schemas/spec.schema.json \
  share/magpend/docs/model.md share/doc/magpend/README.md share/doc/magpend/LICENSE \
  share/doc/magpend/CITATION.cff share/doc/magpend/CHANGELOG.md share/doc/magpend/docs/specs.md \
  share/doc/magpend/docs/guide.md share/bash-completion/completions/magpend; do
  [ -f "$root/$f" ] || { echo "FAIL: $f is not installed"; status=1; }
done
if command -v help2man >/dev/null && [ ! -f "$root/share/man/man1/magpend.1" ]; then
  echo "FAIL: share/man/man1/magpend.1 is not installed"
  status=1
fi
# The installed binary, from a folder that is not the checkout, on a copy of an example spec.
cp "$root/share/magpend/experiments/fig04a.yaml" "$work/elsewhere/"
(cd "$work/elsewhere" && MAGPEND_NO_PROGRESS=1 "$root/bin/magpend" run -q fig04a.yaml) ||
  { echo "FAIL: the installed magpend could not run fig04a.yaml"; status=1; }
grep -q '"status": "ok"' "$work/elsewhere/build/out/fig04a/result.json" 2>/dev/null ||
  { echo "FAIL: no ok result in ./build/out/fig04a of the run's folder"; status=1; }
[ $status -eq 0 ] && echo "staged install: complete; the installed binary runs outside the checkout"
exit $status
