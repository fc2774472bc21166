#!/usr/bin/env bash
# The simulation commands of divesim load no graphics library; render goes through the module.
#   core_loads_no_graphics.sh DIVESIM SOURCE_DIR RENDER(0|1) GUI(0|1)
# Checks, failing on the first miss:
#   - ldd: the executable needs no GL, X11, GLFW, LLVM or OSMesa library;
#   - LD_DEBUG=libs: --version, --help, scenarios, controllers, run, compare, a sweep shard and
#     linearize --no-figure load none at run time either (not even through dlopen);
#   - --help still lists render and gui;
#   - with rendering: `divesim render --help` does load OSMesa (so the check above can see it), so does
#     `divesim compare --render` (refused here for its camera before anything runs: exit 2), and a
#     missing module is a message naming the path tried and exit status 1.
set -u
exe=$1 source_dir=$2 with_render=$3 with_gui=$4
graphics='lib(OSMesa|GL|GLX|GLU|EGL|GLdispatch|glapi|gallium[^ ]*|LLVM[^ ]*|X11|xcb|Xext|glfw)\.so'
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# Runs divesim ARGS... under LD_DEBUG=libs: its exit status in $status, the graphics libraries the
# dynamic loader mapped or looked for in $loaded (empty when none).
trace() {
  rm -f "$work"/ld.*
  LD_DEBUG=libs LD_DEBUG_OUTPUT="$work/ld" "$exe" "$@" >"$work/stdout" 2>"$work/stderr"
  status=$?
  loaded=$(cat "$work"/ld.* | grep -oE "$graphics" | sort -u | tr '\n' ' ')
}

needed=$(ldd "$exe" | grep -oE "$graphics" | sort -u | tr '\n' ' ')
[ -z "$needed" ] || fail "ldd $exe lists $needed"
[ -n "$needed" ] || echo "ok: ldd lists $(ldd "$exe" | wc -l) libraries, no graphics one"

check_core() {
  trace "$@"
  if [ "$status" -ne 0 ]; then
    fail "divesim $* exited with $status: $(head -c 600 "$work/stderr")"
  elif [ -n "$loaded" ]; then
    fail "divesim $* loaded $loaded"
  else
    echo "ok: divesim $* loads no graphics library"
  fi
}

export DIVESIM_DATA_DIR=$source_dir
check_core --version
check_core --help
check_core scenarios
check_core controllers
check_core run stern_plus40 -o "$work/run" -q
check_core compare backstepping_3m --controllers backstepping,pid -o "$work/compare"
check_core sweep "$source_dir/tests/sweep/data/small_sweep.toml" -o "$work/shard" --shard 1/8 -q
check_core linearize remus_pid_10m -o "$work/linearize" --no-figure

"$exe" --help >"$work/help" 2>&1
for command in run compare sweep scenarios controllers linearize; do
  grep -qE "^ +$command " "$work/help" || fail "divesim --help does not list $command"
done
if [ "$with_render" = 1 ]; then
  grep -qE "^ +render +Simulate" "$work/help" || fail "divesim --help does not list render"
fi
if [ "$with_gui" = 1 ]; then
  grep -qE "^ +gui +Open a window" "$work/help" || fail "divesim --help does not list gui"
fi

if [ "$with_render" = 1 ]; then
  trace render --help
  if [ "$status" -ne 0 ] || ! grep -q -- "--frames-only" "$work/stdout"; then
    fail "divesim render --help: status $status, no --frames-only in its help"
  fi
  case "$loaded" in
    *libOSMesa.so*) echo "ok: divesim render loads the module and with it $loaded" ;;
    *) fail "divesim render --help did not load libOSMesa (loaded: ${loaded:-nothing}): the trace check is blind" ;;
  esac

  trace compare backstepping_3m --controllers pid --render --camera none -o "$work/compare-render"
  if [ "$status" -ne 2 ] || ! grep -q -- "--camera" "$work/stderr"; then
    fail "divesim compare --render --camera none: status $status (expected 2), stderr: $(cat "$work/stderr")"
  fi
  case "$loaded" in
    *libOSMesa.so*) echo "ok: divesim compare --render loads the module (its camera checked there)" ;;
    *) fail "divesim compare --render did not load libOSMesa (loaded: ${loaded:-nothing})" ;;
  esac

  DIVESIM_MODULE_DIR="$work/no-such-dir" "$exe" render --help >"$work/stdout" 2>"$work/stderr"
  status=$?
  if [ "$status" -ne 1 ] || ! grep -q "$work/no-such-dir/divesim-graphics.so" "$work/stderr"; then
    fail "missing module: status $status (expected 1), stderr: $(cat "$work/stderr")"
  else
    echo "ok: missing module: exit 1, $(head -n 1 "$work/stderr")"
  fi
fi

[ "$failures" -eq 0 ] || { echo "$failures check(s) failed"; exit 1; }
echo "all checks passed"
