#!/usr/bin/env bash
# dob-analyze --family (and --window, at the end): a POST /v1/family body from a file or stdin;
# the answer on stdout and exit 0, or the problem on stdout and exit 2 (invalid input) / 3 (a limit).
# Usage: family_cli_test.sh PATH/TO/dob-analyze REPO_ROOT
set -u
bin=$1
root=$2
. "$(dirname "$0")/cli_lib.sh"

# 1. The README example from examples/family.json: a2 = 3 + q1 − q2 + 2q3 reaches −1 < 0, so
#    the family is not robustly stable for any g.
run "example file" 0 --family "$root/examples/family.json"
expect_in "example file" '"robustly_stable":false'
expect_in "example file" '"stable_set":[]'

# 2. s³ + g s² + s + 1 on stdin, g in [0, 5]: (1, 5] by Routh (g > 1), pretty-printed.
echo '{"coefficients": [1, "g", 1, 1], "free": {"name": "g", "range": [0, 5]}}' >"$tmp/cubic.json"
run "cubic stdin" 0 --family --pretty - <"$tmp/cubic.json"
expect_in "cubic stdin" '"from": 1.0'
expect_in "cubic stdin" '"to_closed": true'

# 3. Without --family the same body is not a g-lower request: exit 2, a 400 problem.
run "no flag" 2 "$tmp/cubic.json"
expect_in "no flag" '"status":400'

# 4. An unknown name in an expression: exit 2, the pointer of that coefficient.
echo '{"coefficients": [1, "q"]}' >"$tmp/unknown.json"
run "unknown name" 2 --family "$tmp/unknown.json"
expect_in "unknown name" '"pointer":"/coefficients/1"'

# 5. The degree limit lowered by flag: exit 3, a 422 problem at /coefficients.
run "max-degree flag" 3 --family --max-degree 2 "$tmp/cubic.json"
expect_in "max-degree flag" '"status":422'
expect_in "max-degree flag" '"pointer":"/coefficients"'

# 6. method "numeric" on Barmish's multilinear family (eps = -1/10: a2*a1 - a0 >= 1/10 on the
#    box by hand, robustly stable): no counterexample, a null verdict and the search's effort.
echo '{"coefficients": [1, "1 + q1 + q2", "1 + q1 + q2", "1/2 - 1/10 + 3*q1 + 3*q2 + 2*q1*q2"],
       "parameters": {"q1": [0, 1], "q2": [0, 1]}, "method": "numeric"}' >"$tmp/numeric.json"
run "numeric search" 0 --family "$tmp/numeric.json"
expect_in "numeric search" '"robustly_stable":null'
expect_in "numeric search" '"method":"numeric"'
expect_in "numeric search" '"reason":"no counterexample found'
expect_in "numeric search" '"search":{"found":false,"evaluations":'

# 7. A bad method: exit 2, the pointer /method.
echo '{"coefficients": [1, 1], "method": "edge"}' >"$tmp/method.json"
run "bad method" 2 --family "$tmp/method.json"
expect_in "bad method" '"pointer":"/method"'

# 8. --help mentions the flag.
run "help" 0 --help
expect_in "help" '--family'

# 9. dob-analyze --window on the README's window example (docs/window.md): the summary's window,
#    and --window with --family refused (exit 2).
run "window" 0 --window "$root/examples/window-paper.json"
expect_in "window" '"summary":"use g0 in (24.0173, 512.552) rad/s'
run "window and family" 2 --window --family "$root/examples/window-paper.json"
expect_in "window and family" 'exclude each other'
run "help window" 0 --help
expect_in "help window" '--window'

finish
