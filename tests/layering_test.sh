#!/usr/bin/env bash
# Fails when a module includes a header from a module above it (polynomial ← core ← solvers ←
# proto ← server), or when a public header (*.h) of a module exposes CGAL, cpp-httplib,
# Boost.Asio, Boost.Beast or nlohmann::json. Usage: layering_test.sh SOURCE_DIR
set -u
root=${1:-.}
cd "$root" || exit 2
order=(polynomial core solvers proto server)
fail=0
for i in "${!order[@]}"; do
  mod=${order[$i]}
  for j in "${!order[@]}"; do
    (( j > i )) || continue
    above=${order[$j]}
    hits=$(grep -RnE "#include +\"$above/" "$mod" --include='*.h' --include='*.cc' 2>/dev/null)
    if [ -n "$hits" ]; then
      echo "layering: $mod/ includes $above/ (dependencies point one way: ${order[*]})"
      echo "$hits"
      fail=1
    fi
  done
done
for mod in "${order[@]}"; do
  # <module>/detail/ holds private implementation headers: exempt here, but see below.
  hits=$(grep -RnE '#include +[<"](CGAL/|httplib\.h|nlohmann/|boost/asio|boost/beast)' "$mod" --include='*.h' --exclude-dir=detail 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "layering: a public header of $mod/ includes a backend library header"
    echo "$hits"
    fail=1
  fi
done
# <module>/detail/ is private to the module and its own tests (tests/<module>/, and the fuzz
# harnesses, which drive the private parts of every module on purpose).
for mod in "${order[@]}"; do
  hits=$(grep -RnE '#include +"[a-z]+/detail/' . --include='*.h' --include='*.cc' --exclude-dir='build*' 2>/dev/null |
         grep -vE "^\./($mod|tests/$mod|tests/fuzz)/.*#include +\"$mod/detail/" | grep -E "\"$mod/detail/")
  if [ -n "$hits" ]; then
    echo "layering: $mod/detail/ is private to $mod/"
    echo "$hits"
    fail=1
  fi
done
cgal_units=$(grep -RlE '#include +<CGAL/' polynomial core solvers proto server --include='*.cc' | wc -l)
if (( cgal_units > 2 )); then
  echo "layering: $cgal_units translation units include CGAL; keep them few (polynomial/real_roots.cc)"
  fail=1
fi
if (( fail == 0 )); then echo "layering: ok"; fi
exit $fail
