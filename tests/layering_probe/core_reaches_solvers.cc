// Must NOT compile: dob::core links only base and polynomial, so a solvers header is not on its
// include path (tests/layering_probe/CMakeLists.txt builds this and expects the failure).
#include "solvers/analyze.h"
int main() { return 0; }
