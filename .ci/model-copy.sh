# Sourced by .ci/sanitize and .ci/portable: a temporary copy of the model (the working build is
# untouched), its compiled code built with the flags given. Sets $root, $python and $work (removed
# at exit); the caller then runs tests in $work.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
python=${PYTHON:-$root/.venv/bin/python}
work=$(mktemp -d /tmp/crane-model-copy.XXXXXX)
trap 'rm -rf "$work"' EXIT
cp -r "$root/model" "$root/pyproject.toml" "$work/"
find "$work/model" -name '*.so' -delete

build_model_copy() {  # $1: CRANE_NATIVE_CFLAGS for the copy
  (cd "$work" && CRANE_NATIVE_CFLAGS="$1" "$python" -m model.native.build >"$work/build.log" 2>&1) \
    || { cat "$work/build.log" >&2; exit 1; }
}
