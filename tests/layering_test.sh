#!/usr/bin/env bash
# Fails when a module includes a header from a module above it (base ← polynomial ← core ← solvers
# ← proto ← server), when a public header (<module>/include/) exposes CGAL, cpp-httplib,
# Boost.Asio, Boost.Beast or nlohmann::json or a private header, or when a module's CMake target
# puts the repository root on its include path (which would make every header reachable), or when
# core/ or solvers/ writes a JSON pointer instead of a domain path. The
# compiler enforces the rest: a module sees only the include/ directories of the modules it links
# (tests/layering_probe/ proves it). Usage: layering_test.sh SOURCE_DIR
set -u
root=${1:-.}
cd "$root" || exit 2
order=(base polynomial core solvers proto server)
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
  hits=$(grep -RnE '#include +[<"](CGAL/|httplib\.h|nlohmann/|boost/asio|boost/beast|detail/)' "$mod/include" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "layering: a public header of $mod/ includes a backend library header or a private one"
    echo "$hits"
    fail=1
  fi
  hits=$(grep -nE 'target_include_directories\(dob_[a-z]+ .*PROJECT_SOURCE_DIR\}/?( |\))' "$mod/CMakeLists.txt")
  if [ -n "$hits" ]; then
    echo "layering: $mod/CMakeLists.txt puts the repository root on the module's include path"
    echo "$hits"
    fail=1
  fi
done
# Private headers are reached as "detail/..." only from the module's own src/ (and white-box
# tests, whose CMake names the module with PRIVATE_OF).
hits=$(grep -RnE '#include +"detail/' base polynomial core solvers proto server --include='*.h' --include='*.cc' |
       grep -vE '^[a-z]+/src/')
if [ -n "$hits" ]; then
  echo "layering: a private header is included outside its module's src/"
  echo "$hits"
  fail=1
fi
cgal_units=$(grep -RlE '#include +<CGAL/' base polynomial core solvers proto server --include='*.cc' | wc -l)
if (( cgal_units > 2 )); then
  echo "layering: $cgal_units translation units include CGAL; keep them few (polynomial/src/real_roots.cc)"
  fail=1
fi
# core/ and solvers/ name fields by domain path (core/domain_path.h); JSON pointers are proto/'s
# (proto/wire_pointer.h maps them). A string literal that opens like a pointer is a wire leak.
hits=$(grep -RnE '"/[a-z_]' core solvers --include='*.h' --include='*.cc')
if [ -n "$hits" ]; then
  echo "layering: core/ or solvers/ writes a JSON pointer; name the field by domain path instead"
  echo "$hits"
  fail=1
fi
if (( fail == 0 )); then echo "layering: ok"; fi
exit $fail
