#!/usr/bin/env bash
# `cmake --install` into a temporary prefix (cmake/DobInstall.cmake, README "Install"): both
# binaries in bin/, their man pages in share/man/man1/, the examples in share/dob-robust/examples/;
# the installed dob-analyze answers an installed example from anywhere; both print the project's
# version; the pages render without groff warnings (when groff/man are present) and list every
# flag of the program's --help.
# Usage: install_test.sh CMAKE BUILD_DIR REPO_ROOT VERSION
set -u
cmake=$1
build=$2
root=$3
version=$4
. "$root/tests/server/cli_lib.sh"

prefix=$tmp/prefix
if ! "$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1; then
  fail "cmake --install: $(tail -n 20 "$tmp/install.log")"
  finish
fi

# 1. The tree.
for f in bin/dob-analyze bin/dob-server; do
  [ -x "$prefix/$f" ] || fail "not installed or not executable: $f"
done
for f in share/man/man1/dob-analyze.1 share/man/man1/dob-server.1; do
  [ -s "$prefix/$f" ] || fail "not installed: $f"
done
for example in "$root"/examples/*.json; do
  cmp -s "$example" "$prefix/share/dob-robust/examples/$(basename "$example")" ||
    fail "example not installed as is: $(basename "$example")"
done

# 2. The installed dob-analyze on an installed example, from another directory.
bin=$prefix/bin/dob-analyze
cd "$tmp" || exit 1
run "installed example" 0 "$prefix/share/dob-robust/examples/paper-interval.json"
expect_in "installed example" '"g_lower":24.01732303617'
run "installed family example" 0 --family "$prefix/share/dob-robust/examples/family.json"
expect_in "installed family example" '"robustly_stable":false'

# 3. One version: CMake's project(VERSION), printed by both binaries.
run "dob-analyze --version" 0 --version
[ "$out" = "dob-analyze (dob-robust) $version" ] || fail "dob-analyze --version: '$out', want version $version"
server_version=$("$prefix/bin/dob-server" --version 2>&1)
[ "$server_version" = "dob-server (dob-robust) $version" ] ||
  fail "dob-server --version: '$server_version', want version $version"

# 4. The pages: the version in the title line, no groff warnings, every --help flag in the
#    rendered text (hyphens must stay ASCII so that options can be copied).
for program in dob-analyze dob-server; do
  page=$prefix/share/man/man1/$program.1
  grep -q "^\.TH $(tr a-z A-Z <<<"$program") 1 \"\" \"dob-robust $version\"" "$page" || fail "$program.1: title line"
  if command -v groff >/dev/null; then
    warnings=$(groff -man -Tutf8 -ww -z "$page" 2>&1)
    [ -z "$warnings" ] || fail "$program.1: groff warnings: ${warnings:0:300}"
  fi
  if command -v man >/dev/null; then
    rendered=$(MANWIDTH=100 LC_ALL=C.UTF-8 man -l "$page" 2>"$tmp/man.err")
    [ -n "$rendered" ] || fail "$program.1: man -l rendered nothing: $(head -c 300 "$tmp/man.err")"
    for flag in $("$prefix/bin/$program" --help | grep -oE -- '--[a-z][a-z-]*[a-z]' | sort -u); do
      grep -qF -- "$flag" <<<"$rendered" || fail "$program.1: $flag (in --help) is not in the rendered page"
    done
    for section in NAME SYNOPSIS OPTIONS; do
      grep -qx "$section" <<<"$rendered" || fail "$program.1: no $section section"
    done
  fi
done
if command -v man >/dev/null; then
  rendered=$(MANWIDTH=100 LC_ALL=C.UTF-8 man -l "$prefix/share/man/man1/dob-analyze.1")
  for section in DESCRIPTION 'EXIT STATUS' EXAMPLES; do
    grep -qx "$section" <<<"$rendered" || fail "dob-analyze.1: no $section section"
  done
  grep -qF 'dob-analyze - exact robust-stability sets' <<<"$rendered" || fail "dob-analyze.1: NAME line"
  grep -qF 'parallel --pipe -N 1000 --keep-order' <<<"$rendered" || fail "dob-analyze.1: the examples are not verbatim"
fi

finish
