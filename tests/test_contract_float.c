/* tests/test_contract.c in the float build (GRANFLOW_REAL float) */
#define GRANFLOW_REAL float
#include "test_contract.c"
