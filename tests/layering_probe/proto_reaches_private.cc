// Must NOT compile: a private header of dob::solvers (solvers/src/detail/) is not on the include
// path of a module that links it.
#include "detail/g0_sweep.h"
int main() { return 0; }
