// Must compile: the control for the probes beside it (a public header of a linked module).
#include "polynomial/polynomial.h"
int main() { return 0; }
