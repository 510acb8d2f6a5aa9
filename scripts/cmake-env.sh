# Sourced by the scripts that configure a build tree (setup, test-sanitized,
# fuzz). A new tree uses Ninja when it is installed (scripts/setup installs
# ninja-build): Ninja compiles a library's dependents while the library is
# still compiling, where Make waits for it, which keeps both cores busy. An
# existing tree keeps its generator (CMake reads CMAKE_GENERATOR for new trees only).
if [ -z "${CMAKE_GENERATOR:-}" ] && command -v ninja >/dev/null 2>&1; then
  export CMAKE_GENERATOR=Ninja
fi
