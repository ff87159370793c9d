#!/usr/bin/env bash
# `cmake --install` gives a package another project builds against: examples/ (a CMake project
# of its own) is configured against a fresh install, built, and its bake gives the bytes of
# `meso bake` with the same options. The install holds the public headers and only the private
# ones they need; the installed command finds its helper programs.
set -uo pipefail
src="${MESO_SOURCE_DIR:?}"
bin="${MESO_BINARY_DIR:?}"
meso="${MESO_EXE:?}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$bin" --prefix "$work/prefix" >"$work/install.log" 2>&1 || fail "install: $(tail -5 "$work/install.log")"
prefix="$work/prefix"
[[ -f $prefix/include/meso/meso.h && -f $prefix/include/meso/jobs/bake_job.h ]] || fail "public headers not installed"
[[ ! -e $prefix/include/meso/bake/packet_rays.h ]] || fail "a private header was installed"
[[ -f $prefix/lib/cmake/meso/mesoConfig.cmake ]] || fail "no CMake package"
# Every installed header is one the public headers reach, and it compiles on its own terms.
installed=$(cd "$prefix/include" && find meso -name '*.h' | sort)
diff <(echo "$installed") <(sort "$bin/installed_headers.txt") >/dev/null ||
    fail "installed headers differ from the public closure"

flags=()
# A sanitized meso's archives need the sanitizers' runtime in the program that links them.
[[ -n ${MESO_SANITIZED:-} ]] && flags+=(-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined)
cmake -S "$src/examples" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" "${flags[@]}" >"$work/configure.log" 2>&1 ||
    fail "configure the examples: $(tail -20 "$work/configure.log")"
cmake --build "$work/build" >"$work/build.log" 2>&1 || fail "build the examples: $(tail -30 "$work/build.log")"

cd "$work" || exit 1
sphere="$src/data/sample/sphere.obj"
"$work/build/bake" "$sphere" "$sphere" example.png >example.log 2>&1 || fail "example bake: $(cat example.log)"
grep -q "^wrote example_normal.png" example.log || fail "example output: $(cat example.log)"
"$meso" -q bake --high "$sphere" --low "$sphere" -o cli.png --map normal --map ao --size 512 ||
    fail "meso bake"
cmp -s example_normal.png cli_normal.png || fail "the example's normal map differs from meso bake's"
cmp -s example_ao.png cli_ao.png || fail "the example's AO map differs from meso bake's"

# The installed command runs from its prefix and finds the image reader in lib/meso/.
"$prefix/bin/meso" --version >/dev/null || fail "installed meso does not run"
"$prefix/bin/meso" -q convert cli_normal.png -o n.tif >/dev/null 2>err || fail "write tif: $(cat err)"
"$prefix/bin/meso" info n.tif >info.txt 2>&1 ||
    fail "installed meso reads a TIFF: $(cat info.txt)"
echo "ok: installed package built the example; its bake equals meso bake's"
